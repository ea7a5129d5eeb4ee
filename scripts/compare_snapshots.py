#!/usr/bin/python3
"""Compare two behaviour snapshots of mfstab (scripts/snapshot_outputs.sh) file by file.

    /usr/bin/python3 scripts/compare_snapshots.py A B

Every file is compared byte for byte, except where a rule below says how; the tables of what each
rule leaves out (keys, columns, lines, files, by name) are in scripts/snapshot_rules.py:
  - JSON files: compared as parsed values after removing the PROVENANCE_KEYS and TIMING_KEYS (by
    key name, at any depth). Numbers are compared exactly.
  - CSV files matched by TIMING_COLUMNS: those columns are removed, the rest compared as text.
  - paper_numbers rows (TIMING_QUANTITIES) whose "ours" is a timing: that value is removed.
  - Text files (the commands' .stdout/.stderr, logs, Markdown): the MASKED_LINES patterns replace
    the timings (or the version) they match by <T>, then lines are compared.
  - HTML files: the embedded JSON documents are compared as JSON, the rest of the page as text.
  - The snapshot's own folder (an absolute path some outputs embed) is replaced by <SNAPSHOT> in
    every text file and JSON string.
  - TIMING_FILES: files whose whole content is a timing or depends on one (a chart of CPU time):
    only their presence is compared; they are listed at the end.
  - PROVENANCE_FILES: the snapshot's own records of where and when (never compared).
  - Symbolic links: their targets are compared.
Prints every difference (file and key, column or line; at most COMPARE_LIMIT per file, default 20,
0 for all) and the files present in one folder only.
Exit code: 0 no difference, 1 differences, 2 bad input.
"""
import collections
import csv
import fnmatch
import io
import json
import os
import re
import sys

# what is provenance or timing, by name: the tables beside this script
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.dont_write_bytecode = True
from snapshot_rules import (EMBEDDED_JSON, MASKED_LINES, PROVENANCE_FILES,  # noqa: E402
                            PROVENANCE_KEYS, TIMING_COLUMNS, TIMING_FILES, TIMING_KEYS,
                            TIMING_QUANTITIES)

MAX_REPORTED = int(os.environ.get("COMPARE_LIMIT", "20"))  # differences printed per file (0: all)


def files_of(root):
    """Relative paths of every file and link under root (folders are implied by them)."""
    out = {}
    for folder, dirs, names in os.walk(root, followlinks=False):
        empty = not dirs and not names
        for d in list(dirs):
            p = os.path.join(folder, d)
            if os.path.islink(p):
                out[os.path.relpath(p, root)] = p
                dirs.remove(d)
        for n in names:
            p = os.path.join(folder, n)
            out[os.path.relpath(p, root)] = p
        if empty and folder != root:
            out[os.path.relpath(folder, root) + "/"] = folder  # an empty folder
    return out


def matches(rel, pattern):
    return fnmatch.fnmatchcase(rel, pattern) or fnmatch.fnmatchcase(os.path.basename(rel), pattern)


def rule_for(rel, table):
    for pattern, *rest in table:
        if matches(rel, pattern):
            return rest
    return None


class Report:
    def __init__(self):
        self.differences = 0

    def file(self, rel, lines):
        if not lines:
            return
        self.differences += 1
        print(f"DIFF {rel}")
        shown = lines if MAX_REPORTED <= 0 else lines[:MAX_REPORTED]
        for line in shown:
            print(f"    {line}")
        if len(lines) > len(shown):
            print(f"    ... and {len(lines) - MAX_REPORTED} more")


# --- JSON -----------------------------------------------------------------------------------------

def timing_row(d):
    q = d.get("quantity")
    return isinstance(q, str) and "ours" in d and any(q.startswith(t) for t in TIMING_QUANTITIES)


def strip_json(v, roots):
    if isinstance(v, dict):
        drop = PROVENANCE_KEYS | TIMING_KEYS | ({"ours"} if timing_row(v) else set())
        return {k: strip_json(x, roots) for k, x in v.items() if k not in drop}
    if isinstance(v, list):
        return [strip_json(x, roots) for x in v]
    if isinstance(v, str):
        return replace_roots(v, roots)
    return v


def json_diff(a, b, path="$"):
    out = []
    if type(a) is not type(b) and not (isinstance(a, (int, float)) and isinstance(b, (int, float))
                                       and not isinstance(a, bool) and not isinstance(b, bool)):
        return [f"{path}: {short(a)} != {short(b)}"]
    if isinstance(a, dict):
        for k in sorted(set(a) | set(b)):
            if k not in b:
                out.append(f"{path}.{k}: only in A ({short(a[k])})")
            elif k not in a:
                out.append(f"{path}.{k}: only in B ({short(b[k])})")
            else:
                out += json_diff(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, list):
        if len(a) != len(b):
            out.append(f"{path}: {len(a)} items != {len(b)} items")
        for i, (x, y) in enumerate(zip(a, b)):
            out += json_diff(x, y, f"{path}[{i}]")
    elif a != b or type(a) is not type(b):
        out.append(f"{path}: {short(a)} != {short(b)}")
    return out


def short(v):
    s = json.dumps(v) if not isinstance(v, str) else repr(v)
    return s if len(s) <= 120 else s[:117] + "..."


def parse_json(text):
    # NaN and Infinity as Python's json reads them; duplicate keys would be lost: refuse them
    def no_duplicates(pairs):
        keys = [k for k, _ in pairs]
        if len(keys) != len(set(keys)):
            raise ValueError("duplicate key " + repr(next(k for k in keys if keys.count(k) > 1)))
        return dict(pairs)
    return json.loads(text, object_pairs_hook=no_duplicates)


def compare_json(rel, a_bytes, b_bytes, roots):
    try:
        a = parse_json(a_bytes.decode("utf-8"))
        b = parse_json(b_bytes.decode("utf-8"))
    except (ValueError, UnicodeDecodeError) as e:
        # not JSON (or broken JSON in one of them): compare as text
        return [f"not parsed as JSON ({e}); compared as text"] + compare_text(rel, a_bytes, b_bytes,
                                                                              roots)
    return json_diff(strip_json(a, roots[0]), strip_json(b, roots[1]))


# --- CSV and text ---------------------------------------------------------------------------------

def replace_roots(text, roots):
    for r in roots:
        text = text.replace(r, "<SNAPSHOT>")
    return text


masked_lines = collections.Counter()  # lines of A whose timing was masked, by rule


def normalise_lines(rel, text, count=False):
    rules = [(re.compile(rx), what) for pattern, rx, what in MASKED_LINES if matches(rel, pattern)]
    lines = text.split("\n")
    if not rules:
        return lines
    out = []
    for line in lines:
        for rx, what in rules:
            new = rx.sub(mask, line)
            if new != line and count:
                masked_lines[what] += 1
            line = new
        out.append(line)
    return out


def mask(m):
    """The match with each group (a timing) replaced by <T>; the whole match if it has no group."""
    if m.re.groups == 0:
        return "<T>"
    s, last, base = "", 0, m.start()
    for g in range(1, m.re.groups + 1):
        if m.start(g) < 0:
            continue
        s += m.string[base + last:m.start(g)] + "<T>"
        last = m.end(g) - base
    return s + m.string[base + last:m.end()]


def line_diff(a_lines, b_lines):
    out = []
    if len(a_lines) != len(b_lines):
        out.append(f"{len(a_lines)} lines != {len(b_lines)} lines")
    for i, (x, y) in enumerate(zip(a_lines, b_lines)):
        if x != y:
            out.append(f"line {i + 1}: A {x[:150]!r}")
            out.append(f"        B {y[:150]!r}")
    if len(a_lines) != len(b_lines):
        longer, which = (a_lines, "A") if len(a_lines) > len(b_lines) else (b_lines, "B")
        common = min(len(a_lines), len(b_lines))
        for i in range(common, min(len(longer), common + 3)):
            out.append(f"line {i + 1}: only in {which} {longer[i][:150]!r}")
    return out


def compare_text(rel, a_bytes, b_bytes, roots):
    a = replace_roots(a_bytes.decode("utf-8", "surrogateescape"), roots[0])
    b = replace_roots(b_bytes.decode("utf-8", "surrogateescape"), roots[1])
    return line_diff(normalise_lines(rel, a, count=True), normalise_lines(rel, b))


def compare_csv(rel, columns, a_bytes, b_bytes, roots):
    def table(data, root):
        rows = list(csv.reader(io.StringIO(replace_roots(data.decode("utf-8"), root))))
        if not rows:
            return [], []
        keep = [i for i, name in enumerate(rows[0]) if name not in columns]
        return rows[0], [",".join(r[i] for i in keep if i < len(r)) for r in rows]
    ha, a = table(a_bytes, roots[0])
    hb, b = table(b_bytes, roots[1])
    out = []
    for name in columns:
        if (name in ha) != (name in hb):
            out.append(f"timing column {name!r} in {'A' if name in ha else 'B'} only")
    return out + line_diff(a, b)


def compare_html(rel, a_bytes, b_bytes, roots):
    """The embedded JSON documents as JSON, the page around them as text."""
    def split(data):
        text = data.decode("utf-8", "surrogateescape")
        docs = [m.group(2) for m in EMBEDDED_JSON.finditer(text)]
        page = EMBEDDED_JSON.sub(lambda m: m.group(1) + "<JSON>" + m.group(3), text)
        return page, docs
    pa, da = split(a_bytes)
    pb, db = split(b_bytes)
    out = compare_text(rel, pa.encode("utf-8", "surrogateescape"),
                       pb.encode("utf-8", "surrogateescape"), roots)
    if len(da) != len(db):
        out.append(f"{len(da)} embedded JSON documents != {len(db)}")
    for i, (x, y) in enumerate(zip(da, db)):
        out += [f"embedded JSON {i}: {d}" for d in
                compare_json(rel, x.encode(), y.encode(), roots)]
    return out


def is_text(data):
    return b"\0" not in data[:8192]


# --- the comparison -------------------------------------------------------------------------------

def compare(a_root, b_root):
    report = Report()
    fa, fb = files_of(a_root), files_of(b_root)
    roots = ([a_root, os.path.realpath(a_root)], [b_root, os.path.realpath(b_root)])
    presence_only = []
    for rel in sorted(set(fa) - set(fb)):
        if rule_for(rel, PROVENANCE_FILES) is None:
            report.file(rel, ["only in A"])
    for rel in sorted(set(fb) - set(fa)):
        if rule_for(rel, PROVENANCE_FILES) is None:
            report.file(rel, ["only in B"])
    for rel in sorted(set(fa) & set(fb)):
        pa, pb = fa[rel], fb[rel]
        if rel.endswith("/"):
            continue
        if rule_for(rel, PROVENANCE_FILES) is not None:
            continue
        if os.path.islink(pa) or os.path.islink(pb):
            ta = os.readlink(pa) if os.path.islink(pa) else "(not a link)"
            tb = os.readlink(pb) if os.path.islink(pb) else "(not a link)"
            report.file(rel, [] if ta == tb else [f"link target {ta!r} != {tb!r}"])
            continue
        why = rule_for(rel, TIMING_FILES)
        if why is not None:
            presence_only.append((rel, why[0]))
            continue
        with open(pa, "rb") as f:
            a = f.read()
        with open(pb, "rb") as f:
            b = f.read()
        if a == b:
            continue
        if rel.endswith(".json"):
            report.file(rel, compare_json(rel, a, b, roots))
            continue
        if rel.endswith(".html"):
            report.file(rel, compare_html(rel, a, b, roots))
            continue
        columns = rule_for(rel, list(TIMING_COLUMNS.items()))
        if columns is not None and rel.endswith(".csv"):
            report.file(rel, compare_csv(rel, columns[0], a, b, roots))
            continue
        if is_text(a) and is_text(b):
            report.file(rel, compare_text(rel, a, b, roots))
            continue
        report.file(rel, [f"binary files differ ({len(a)} and {len(b)} bytes)"])
    print(f"compared {len(set(fa) & set(fb))} files present in both "
          f"({len(fa)} in A, {len(fb)} in B)")
    if presence_only:
        print(f"compared for presence only ({len(presence_only)} files whose content is a timing):")
        for rel, why in presence_only:
            print(f"    {rel}: {why}")
    print("provenance keys removed from JSON:", ", ".join(sorted(PROVENANCE_KEYS)))
    print("timing keys removed from JSON:", ", ".join(sorted(TIMING_KEYS)))
    print("paper_numbers rows whose 'ours' is a timing:", "; ".join(TIMING_QUANTITIES))
    print("timing columns removed from CSV:",
          "; ".join(f"{k}: {', '.join(v)}" for k, v in TIMING_COLUMNS.items()))
    if masked_lines:
        print(f"text lines with timings masked: {sum(masked_lines.values())} "
              f"({', '.join(f'{k} {v}' for k, v in sorted(masked_lines.items()))})")
    if report.differences:
        print(f"{report.differences} files differ")
        return 1
    print("no difference")
    return 0


def main(argv):
    if len(argv) != 3:
        print("usage: /usr/bin/python3 scripts/compare_snapshots.py A B", file=sys.stderr)
        return 2
    a, b = argv[1], argv[2]
    for d in (a, b):
        if not os.path.isdir(d):
            print(f"compare_snapshots: '{d}' is not a folder", file=sys.stderr)
            return 2
        if not os.path.isfile(os.path.join(d, "commands.txt")):
            print(f"compare_snapshots: '{d}' holds no commands.txt (not a snapshot)",
                  file=sys.stderr)
            return 2
    return compare(os.path.abspath(a).rstrip("/"), os.path.abspath(b).rstrip("/"))


if __name__ == "__main__":
    sys.exit(main(sys.argv))
