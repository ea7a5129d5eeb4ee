#!/usr/bin/python3
"""The main job's committed figures hold only deterministic content (issue 27, item 7).

    publish_figures.py keep FIGURES RECORD                      before the job: the reference copy
    publish_figures.py publish FIGURES RECORD [--update-reference]   after it

`keep` copies every file of FIGURES that git tracks (or, outside a git checkout, every file) to
RECORD/reference/. The job's commands then write FIGURES in place. `publish` looks at every file
that differs from its reference copy, saves the job's own version to RECORD/run/ (the run record,
untracked: RECORD is in .gitignore) and leaves in FIGURES:
  - JSON: the new content without the provenance of the run (created_utc, git_revision,
    absolute_path: RECORD/run/ keeps them), and with the reference's timings (TIMING_KEYS and the
    "ours" of paper_numbers rows named by TIMING_QUANTITIES, scripts/snapshot_rules.py);
  - CSV: the new rows, with the reference's timing columns (TIMING_COLUMNS) on every row the
    reference has, a row named by its identity columns (ROW_IDENTITY, else by every non-timing
    column): a changed result keeps the committed timing, a new row takes this run's;
  - the charts drawn from timings (TIMING_FILES): the reference;
  - anything else: the new file.
A file whose published content equals its reference (as JSON or as CSV rows) is left byte for byte
as it was. With --update-reference the timings of this run replace the reference's (provenance is
never committed). Prints what changed; the exit status is 0.
"""
import fnmatch
import json
import pathlib
import shutil
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from snapshot_rules import (ROW_IDENTITY, TIMING_COLUMNS, TIMING_FILES, TIMING_KEYS,  # noqa
                            TIMING_QUANTITIES)

# where and when the file was made: the run record's, never a committed file's
RUN_PROVENANCE = {"created_utc", "git_revision", "absolute_path"}


def tracked_files(figures):
    """The files of FIGURES a clone holds (git ls-files), or all of them outside a checkout."""
    try:
        out = subprocess.run(["git", "-C", str(figures), "ls-files", "-z", "."], check=True,
                             capture_output=True).stdout.decode()
        files = [pathlib.Path(p) for p in out.split("\0") if p]
        if files:
            return files
    except (OSError, subprocess.CalledProcessError):
        pass
    return [p.relative_to(figures) for p in figures.rglob("*") if p.is_file()]


def written_files(figures, record):
    """The files of FIGURES the job may have written: tracked, or new and not ignored."""
    files = set(tracked_files(figures))
    try:
        out = subprocess.run(["git", "-C", str(figures), "ls-files", "-z", "--others",
                              "--exclude-standard", "."], check=True,
                             capture_output=True).stdout.decode()
        files |= {pathlib.Path(p) for p in out.split("\0") if p}
    except (OSError, subprocess.CalledProcessError):
        pass
    return sorted(f for f in files
                  if (figures / f).is_file() and record not in (figures / f).parents)


def is_timing_quantity(row):
    q = row.get("quantity")
    return isinstance(q, str) and any(q.startswith(t) for t in TIMING_QUANTITIES)


def match_key(item):
    for k in ("tag", "quantity"):
        if isinstance(item, dict) and isinstance(item.get(k), str):
            return (k, item[k])
    return None


def merge_json(new, ref, update):
    """new without the run's provenance, with ref's timings at the same place (unless update)."""
    if isinstance(new, dict):
        r = ref if isinstance(ref, dict) else {}
        out = {}
        for k, v in new.items():
            if k in RUN_PROVENANCE:
                continue
            if k in TIMING_KEYS and not update and k in r:
                out[k] = r[k]
            elif k == "ours" and is_timing_quantity(new) and not update and "ours" in r:
                out[k] = r[k]
            else:
                out[k] = merge_json(v, r.get(k), update)
        return out
    if isinstance(new, list):
        ref_list = ref if isinstance(ref, list) else []
        by_key = {match_key(x): x for x in ref_list if match_key(x) is not None}
        out = []
        for i, v in enumerate(new):
            key = match_key(v)
            if key is not None:
                out.append(merge_json(v, by_key.get(key), update))
            else:
                out.append(merge_json(v, ref_list[i] if i < len(ref_list) else None, update))
        return out
    return new


def rule_of(rel, rules):
    for pattern, columns in rules.items():
        if fnmatch.fnmatch(str(rel), pattern) or fnmatch.fnmatch(rel.name, pattern):
            return columns
    return []


def timing_columns(rel):
    return rule_of(rel, TIMING_COLUMNS)


def merge_csv(new_text, ref_text, columns, update, identity=()):
    """The new rows; a row the reference has (the same identity columns, or, without them in the
    header, the same non-timing columns) takes the reference's timings."""
    if update or '"' in new_text or '"' in ref_text:
        return new_text
    new_lines, ref_lines = new_text.split("\n"), ref_text.split("\n")
    if not new_lines or not ref_lines or new_lines[0] != ref_lines[0]:
        return new_text
    header = new_lines[0].split(",")
    timed = [i for i, name in enumerate(header) if name in columns]
    named = [i for i, name in enumerate(header) if name in identity]
    if len(named) != len(identity) or not identity:
        named = [i for i in range(len(header)) if i not in timed]

    def key(fields):
        return tuple(fields[i] for i in named if i < len(fields))

    reference = {}
    for line in ref_lines[1:]:
        if line:
            fields = line.split(",")
            reference[key(fields)] = fields
    out = [new_lines[0]]
    for line in new_lines[1:]:
        fields = line.split(",")
        old = reference.get(key(fields)) if line else None
        if old is not None and len(old) == len(fields):
            fields = [old[i] if i in timed else f for i, f in enumerate(fields)]
        out.append(",".join(fields))
    return "\n".join(out)


def published(rel, new_path, ref_path, update):
    """The bytes FIGURES/rel should hold: the new file's, merged with its reference copy."""
    new = new_path.read_bytes()
    ref = ref_path.read_bytes() if ref_path.is_file() else None
    if any(fnmatch.fnmatch(str(rel), p) or fnmatch.fnmatch(rel.name, p) for p, _ in TIMING_FILES):
        return new if update or ref is None else ref
    if rel.suffix == ".json":
        try:
            new_doc = json.loads(new)
            ref_doc = json.loads(ref) if ref is not None else None
        except ValueError:
            return new
        doc = merge_json(new_doc, ref_doc, update)
        if ref is not None and doc == ref_doc:
            return ref
        if doc == new_doc:
            return new
        return (json.dumps(doc, indent=2, ensure_ascii=False) + "\n").encode()
    columns = timing_columns(rel)
    if rel.suffix == ".csv" and columns and ref is not None:
        text = merge_csv(new.decode(), ref.decode(), columns, update,
                         rule_of(rel, ROW_IDENTITY)).encode()
        return ref if text == ref else text
    return new


def keep(figures, record):
    reference = record / "reference"
    if record.exists():
        shutil.rmtree(record)
    for rel in tracked_files(figures):
        if (figures / rel).is_file() and record not in (figures / rel).parents:
            (reference / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(figures / rel, reference / rel)


def publish(figures, record, update):
    reference, run = record / "reference", record / "run"
    changed, kept = [], []
    for rel in written_files(figures, record):
        path, ref_path = figures / rel, reference / rel
        new = path.read_bytes()
        if ref_path.is_file() and new == ref_path.read_bytes():
            continue
        (run / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(path, run / rel)  # the job's own version, provenance and timings included
        out = published(rel, path, ref_path, update)
        if out != new:
            path.write_bytes(out)
        (kept if ref_path.is_file() and out == ref_path.read_bytes() else changed).append(rel)
    print(f"publish: {len(kept)} files differ from the committed copy only in provenance or "
          f"timings and are left as committed; this run's versions are in {run}")
    for rel in changed:
        print(f"publish: changed {figures / rel}")
    if not update:
        print("publish: the committed timings and speed charts are kept "
              "(bash scripts/figures.sh --update-reference replaces them with this run's)")


def main(argv):
    flags = argv[4:]
    if len(argv) < 4 or argv[1] not in ("keep", "publish") or flags not in (
            [], ["--update-reference"]):
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    figures, record = pathlib.Path(argv[2]).resolve(), pathlib.Path(argv[3]).resolve()
    if argv[1] == "keep":
        keep(figures, record)
    else:
        publish(figures, record, argv[4:] == ["--update-reference"])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
