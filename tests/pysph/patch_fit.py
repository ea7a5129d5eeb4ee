"""Growth rate of a mode amplitude A(t) recorded during a run: log-linear fit over the linear phase.

The linear phase ends at the first sample where |A| exceeds the cap (nonlinearity) or at the end of
the run. Within it:
- monotone A (fewer than 4 sign changes): fit ln|A| = a + s t over the second half of the phase (the
  decaying root of a displacement or velocity seed has faded there by e^{-(s1 - s2) t/2});
- oscillating A: fit ln of the peaks of |A| (one per half period) against their times, first peak
  dropped. The slope is the real part of the root; its standard error comes from the fit residuals.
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


def fit_growth(t, a, cap):
    """{rate, stderr, window, points, kind} for samples t (s) and amplitudes a (any unit, cap too)."""
    t, a = np.asarray(t, dtype=float), np.asarray(a, dtype=float)
    over = np.flatnonzero(np.abs(a) > cap)
    end = int(over[0]) if over.size else len(a)
    t, a = t[:end], a[:end]
    result = {"rate": None, "stderr": None, "window": None, "points": 0,
              "samples_in_linear_phase": int(end), "stopped_by_cap": bool(over.size)}
    if end < 8:
        result["kind"] = "too-short"
        return result
    sign_changes = int(np.count_nonzero(np.sign(a[1:]) * np.sign(a[:-1]) < 0))
    if sign_changes < 4:
        keep = t >= 0.5 * (t[0] + t[-1])
        keep &= a != 0.0
        rate, stderr = linear_fit(t[keep], np.log(np.abs(a[keep])))
        result.update(kind="monotone", rate=rate, stderr=stderr,
                      window=[float(t[keep][0]), float(t[keep][-1])], points=int(keep.sum()))
        return result
    peaks = half_period_peaks(t, a)[1:]
    times = np.array([p[0] for p in peaks])
    rate, stderr = linear_fit(times, np.log([p[1] for p in peaks]))
    result.update(kind="oscillating", rate=rate, stderr=stderr, points=len(peaks),
                  half_periods=sign_changes,
                  window=[float(times[0]), float(times[-1])] if len(peaks) else None)
    return result
