"""Growth rate of a mode amplitude A(t) recorded during a run: log-linear fit over the linear phase.

The linear phase ends at the first sample where |A| exceeds the cap (nonlinearity) or at the end of
the run. Within it:
- monotone A (fewer than 4 sign changes): fit ln|A| = a + s t over the second half of the phase (the
  decaying root of a displacement or velocity seed has faded there by e^{-(s1 - s2) t/2});
- oscillating A (a sign change): fit ln of the peaks of |A| (one per half period) against their
  times, first peak dropped; with fewer than four such peaks no log fit is made.
The slope is the real part of the root; its standard error comes from the fit residuals.
Independently of any window, map_rate() fits the one-step map (A, V)_{n+1} = G (A, V)_n by least
squares: exact for a single linear mode (its state is (A, V), SCHEME.md), whether it oscillates or not.
"""
import numpy as np


def linear_fit(t, y):
    """Slope and its standard error (None with fewer than four points)."""
    if len(t) < 2:
        return None, None
    if len(t) < 4:
        return float(np.polyfit(t, y, 1)[0]), None
    coefficients, covariance = np.polyfit(t, y, 1, cov=True)
    return float(coefficients[0]), float(np.sqrt(covariance[0, 0]))


def half_period_peaks(t, a):
    """(time, |A|) of the largest |A| between consecutive sign changes."""
    signs = np.sign(a)
    changes = np.flatnonzero(signs[1:] * signs[:-1] < 0) + 1
    peaks = []
    for start, stop in zip(changes[:-1], changes[1:]):
        k = start + int(np.argmax(np.abs(a[start:stop])))
        peaks.append((t[k], abs(a[k])))
    return peaks


def linear_phase_end(a, cap, floor):
    """The first sample where |A| exceeds the cap, or from which |A| stays below the floor for good
    (a zero crossing of an oscillation does not end it); the length if neither."""
    magnitude = np.abs(a)
    over = np.flatnonzero(magnitude > cap)
    below_for_good = np.flatnonzero(np.maximum.accumulate(magnitude[::-1])[::-1] < floor)
    return min(int(over[0]) if over.size else len(a),
               int(below_for_good[0]) if below_for_good.size else len(a))


def map_rate(t, a, v, end):
    """Largest ln|mu| / dt over the eigenvalues mu of the least-squares one-step map of (A, V)."""
    if end < 4:
        return None
    Y = np.vstack([a[:end], v[:end]])
    G = np.linalg.lstsq(Y[:, :-1].T, Y[:, 1:].T, rcond=None)[0].T
    dt = (t[end - 1] - t[0]) / (end - 1)
    return float(np.log(np.abs(np.linalg.eigvals(G)).max()) / dt)


def fit_growth(t, a, cap, floor):
    """{rate, stderr, window, points, kind} for samples t (s) and amplitudes a (any unit, cap too)."""
    t, a = np.asarray(t, dtype=float), np.asarray(a, dtype=float)
    end = linear_phase_end(a, cap, floor)
    stopped = "cap" if end < len(a) and abs(a[end]) > cap else ("floor" if end < len(a) else "end")
    t, a = t[:end], a[:end]
    result = {"rate": None, "stderr": None, "window": None, "points": 0,
              "samples_in_linear_phase": int(end), "linear_phase_ended_by": stopped}
    if end < 8:
        result["kind"] = "too-short"
        return result
    sign_changes = int(np.count_nonzero(np.sign(a[1:]) * np.sign(a[:-1]) < 0))
    if sign_changes == 0:
        keep = t >= 0.5 * (t[0] + t[-1])
        keep &= a != 0.0
        tw, yw = t[keep], np.log(np.abs(a[keep]))
        rate, stderr = linear_fit(tw, yw)
        half = len(tw) // 2
        early, late = linear_fit(tw[:half], yw[:half])[0], linear_fit(tw[half:], yw[half:])[0]
        drift = (late - early) / abs(rate) if rate and early is not None and late is not None else None
        result.update(kind="monotone", rate=rate, stderr=stderr, drift=drift,
                      window=[float(tw[0]), float(tw[-1])], points=int(keep.sum()))
        return result
    peaks = half_period_peaks(t, a)[1:]
    if len(peaks) < 4:
        result.update(kind="oscillating-few-periods", half_periods=sign_changes)
        return result
    times = np.array([p[0] for p in peaks])
    rate, stderr = linear_fit(times, np.log([p[1] for p in peaks]))
    result.update(kind="oscillating", rate=rate, stderr=stderr, points=len(peaks),
                  half_periods=sign_changes,
                  window=[float(times[0]), float(times[-1])] if len(peaks) else None)
    return result
