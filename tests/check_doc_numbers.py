#!/usr/bin/python3
"""Every number in README.md and docs/**/*.md equals the committed data it names.

    /usr/bin/python3 tests/check_doc_numbers.py ROOT [--mfstab PROGRAM]   check (ctest: doc_numbers)
    /usr/bin/python3 tests/check_doc_numbers.py ROOT --write              rewrite generated tables

The syntax (NUMBER<!-- data: FILE#PATH -->, <!-- data-file: -->, <!-- table: --> ... <!-- end
table -->, <!-- given (why): ... -->) and the rounding rule are in docs/README.md. Every other
number outside code, comments and references to equations, figures, tables, sections, steps and
issues is an error; a data file under docs/**/data/ gives each of its groups, and each table with
numbers of its own, a provenance.source. With --mfstab, figures/paper_table.md must be what
`mfstab paper-table` makes of figures/*/paper_numbers.json. Then a self-test edits one tied
number, one generated cell and one untied number into each document in memory, and fails unless
the check catches every edit.
"""
import argparse
import csv
import json
import pathlib
import re
import subprocess
import sys
import tempfile

# a sign only after a space or "(" (in "5.2-5.6" the 5.6 is unsigned)
NUMBER = r"(?:(?<![^\s(])[+-])?(?:\d{1,3}(?:,\d{3})+|\d+)(?:\.\d+)?(?:[eE][+-]?\d+)?"
DATA = re.compile(r"(" + NUMBER + r")<!-- data(?:\(([^)]*)\))?: (.+?) -->")
ALIAS = re.compile(r"<!-- data-file: (\w+) = (\S+) -->")
GIVEN = re.compile(r"<!-- given \([^)]+\): ([^>]*) -->")
TABLE = re.compile(r"^<!-- table: (.+) -->$")
END_TABLE = "<!-- end table -->"
REFERENCE_RUN = re.compile(
    r"\b(?:eqs?\.|equations?|Figures?|Fig\.|Tables?|sections?|issues?|examples?|stops?|steps?)"
    r"\s+\(?\d[\d.]*\)?(?:\([a-z]\))?(?:(?:\s*(?:-|,|and|/|or)\s*)\d[\d.]*(?:\([a-z]\))?)*")
TOKEN = re.compile(r"\d[\d,]*(?:\.\d+)?(?:[eE][+-]?\d+)?")


class Failure(Exception):
    pass


def load(root, name, cache):
    if name not in cache:
        path = root / name
        if not path.is_file():
            raise Failure(f"no data file {name}")
        if path.suffix == ".json":
            cache[name] = json.loads(path.read_text())
        elif path.suffix == ".csv":
            with path.open(newline="") as f:
                cache[name] = list(csv.DictReader(f))
        else:
            raise Failure(f"{name}: only .json and .csv data files are read")
    return cache[name]


def split_path(path):
    """a.b[2][k=v]["c.d"] -> ['a', 'b', 2, ('filter', 'k=v'), 'c.d']; brackets nest in a filter."""
    parts, i = [], 0
    while i < len(path):
        if path[i] == ".":
            i += 1
        elif path[i] == "[":
            depth, j = 1, i + 1
            while j < len(path) and depth:
                depth += {"[": 1, "]": -1}.get(path[j], 0)
                j += 1
            if depth:
                raise Failure(f"unbalanced [ in {path}")
            inner = path[i + 1:j - 1]
            if len(inner) > 1 and inner[0] == inner[-1] == '"':
                parts.append(inner[1:-1])  # ["a.key with dots"]
            else:
                parts.append(int(inner) if inner.lstrip("-").isdigit() else ("filter", inner))
            i = j
        else:
            j = i
            while j < len(path) and path[j] not in ".[":
                j += 1
            parts.append(path[i:j])
            i = j
    return parts


def printed(value):
    return str(int(value)) if isinstance(value, float) and value.is_integer() else str(value)


def matches(element, conditions):
    """k=v: the field prints as v; k^=v: it starts with v."""
    if not isinstance(element, dict):
        return False
    for key, value in conditions:
        prefix = key.endswith("^")
        key = key.rstrip("^")
        if key not in element or not (printed(element[key]).startswith(value) if prefix
                                      else printed(element[key]) == value):
            return False
    return True


def conditions_of(text):
    conditions = [c.split("=", 1) for c in text.split("&")]
    if any(len(c) != 2 for c in conditions):
        raise Failure(f"filter [{text}] needs key=value (or key^=prefix), joined by &")
    return conditions


def step(node, part):
    if isinstance(part, tuple):
        if not isinstance(node, list):
            raise Failure(f"filter [{part[1]}] needs a list")
        found = next((e for e in node if matches(e, conditions_of(part[1]))), None)
        if found is None:
            raise Failure(f"no element with [{part[1]}]")
        return found
    if isinstance(part, int):
        if not isinstance(node, list) or not -len(node) <= part < len(node):
            raise Failure(f"no index [{part}]")
        return node[part]
    if not isinstance(node, dict) or part not in node:
        raise Failure(f"no key '{part}'")
    return node[part]


def walk(data, path):
    """The value at path; after a slice [a:b] (elements a to b-1) or a selection [?k=v] (every
    element that matches) the rest of the path maps over the elements."""
    node, many = data, False
    for part in split_path(path):
        selects = isinstance(part, tuple) and (
            re.fullmatch(r"-?\d*:-?\d*", part[1]) or part[1].startswith("?"))
        if selects:
            if many or not isinstance(node, list):
                raise Failure(f"[{part[1]}] needs a list")
            if part[1].startswith("?"):
                node = [e for e in node if matches(e, conditions_of(part[1][1:]))]
            else:
                a, b = (int(x) if x else None for x in part[1].split(":"))
                node = node[a:b]
            many = True
            if not node:
                raise Failure(f"[{part[1]}] selects nothing")
        else:
            node = [step(n, part) for n in node] if many else step(node, part)
    return node


def number(value):
    if isinstance(value, str) and re.fullmatch(NUMBER.replace("(?<![^\\s(])", ""), value):
        return float(value)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise Failure(f"'{value}' is not a number")
    return value


def transform(value, transforms):
    for t in filter(None, (s.strip() for s in (transforms or "").split(","))):
        if t in ("min", "max", "count"):
            if not isinstance(value, list):
                raise Failure(f"{t} needs a list")
            value = len(value) if t == "count" else (min if t == "min" else max)(
                number(v) for v in value)
        elif t == "abs":
            value = abs(number(value))
        elif t[0] in "x/":
            factor = float(t[1:])
            value = number(value) * factor if t[0] == "x" else number(value) / factor
        else:
            raise Failure(f"unknown transform '{t}' (allowed: min, max, count, xF, /F, abs)")
    return value


def resolve(root, reference, aliases, cache, transforms=None):
    if "#" not in reference:
        raise Failure(f"reference '{reference}' is not FILE#PATH")
    name, path = reference.split("#", 1)
    value = transform(walk(load(root, aliases.get(name, name), cache), path), transforms)
    if isinstance(value, list):
        raise Failure(f"{reference} is a list: take its min or max")
    if isinstance(value, str):  # a CSV cell
        try:
            return int(value) if re.fullmatch(r"[+-]?\d+", value) else float(value)
        except ValueError:
            return value
    return value


def agrees(text, value):
    """text is value rounded to the digits written: within half a unit of its last digit."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return False
    mantissa, _, exponent = text.replace(",", "").lower().partition("e")
    decimals = len(mantissa.partition(".")[2])
    unit = 10.0 ** (int(exponent or 0) - decimals)
    return abs(float(text.replace(",", "")) - value) <= 0.5 * unit * (1 + 1e-9)


def cell(fmt, fields):
    try:
        return fmt.format(**fields)
    except KeyError:  # a field this row does not have
        return ""


def render_table(root, spec, aliases, cache):
    aliases = {**aliases, **spec.get("files", {})}
    columns = spec["columns"]
    lines = ["| " + " | ".join(t for t, _ in columns) + " |", "|" + "---|" * len(columns)]
    for row in spec["rows"]:
        fields, formats = {}, row.get("cells", {})  # cells: a row's own format of a column
        for key, value in row.items():
            if key == "cells":
                continue
            if isinstance(value, str) and value.startswith("@"):
                m = re.match(r"@(?:\(([^)]*)\))?(.+)", value)
                value = resolve(root, m.group(2), aliases, cache, m.group(1))
            fields[key] = value
        lines.append("| " + " | ".join(cell(formats.get(t, f), fields) for t, f in columns) + " |")
    return lines


def untied_numbers(line, given):
    line = re.sub(r"<!--.*?-->", " ", re.sub(r"\]\([^)]*\)", "]", line))  # comments, link targets
    found = []
    for m in TOKEN.finditer(REFERENCE_RUN.sub(" ", line)):
        text, before = m.group(0).rstrip(","), m.string[m.start() - 1] if m.start() else " "
        after = m.string[m.end():m.end() + 2]
        if before.isalpha() or before in "_^." or after[:1] in "_^" or (
                after[:1].isalpha() and not (after[:1] in "xh" and not after[1:2].isalpha())):
            continue  # part of a name (lambda1, R0, 2D, C2) or of a formula
        sign = before if before in "+-" and m.string[m.start() - 2:m.start() - 1] in " (" else ""
        if text not in given and sign + text not in given:
            found.append(sign + text)
    return found


def check_table(root, lines, i, aliases, cache):
    """The generated table opened at lines[i]: (its end line, the table it must be, errors, the
    count of numbers in it)."""
    reference = TABLE.match(lines[i]).group(1)
    end = next((j for j in range(i + 1, len(lines)) if lines[j] == END_TABLE), None)
    if end is None:
        return len(lines), lines[i + 1:], [f"table without {END_TABLE}"], 0
    try:
        file, path = reference.split("#", 1)
        data = load(root, aliases.get(file, file), cache)
        wanted = render_table(root, walk(data, path), {**aliases, **data.get("files", {})}, cache)
    except (Failure, KeyError, ValueError, TypeError) as e:
        return end, lines[i + 1:end], [f"table {reference}: {e}"], 0
    differs = [f"the table differs from {reference} (regenerate it with --write)"]
    return end, wanted, differs if lines[i + 1:end] != wanted else [], sum(
        len(TOKEN.findall(r)) for r in wanted[2:])


def check_line(root, line, aliases, given, cache):
    """Errors of one line of prose, and how many numbers it ties."""
    errors = ["an inline code span must close on its line"] if line.count("`") % 2 else []
    line = re.sub(r"`[^`]*`", " ", line)  # inline code is not prose
    if line.count("<!--") != line.count("-->"):
        errors.append("a comment must open and close on one line")
    tied = DATA.findall(line)
    for text, transforms, reference in tied:
        try:  # a bar inside a Markdown table cell is written \|
            value = resolve(root, reference.replace("\\|", "|"), aliases, cache, transforms)
            if not agrees(text, value):
                errors.append(f"{text} is not {reference} = {value!r} (to the digits written)")
        except Failure as e:
            errors.append(f"{reference}: {e}")
    if re.search(r"<!-- data", DATA.sub("", ALIAS.sub("", line))):
        errors.append("a data comment must follow its number directly")
    errors += [f"the number {n} names no data (tie it or list it as given)"
               for n in untied_numbers(DATA.sub(" ", line), given)]
    return errors, len(tied)


def check_document(root, name, text, cache, write=False):
    """Errors of one document, its counts, and the text with its tables regenerated."""
    errors, counts = [], {"inline": 0, "cells": 0}
    aliases = dict(ALIAS.findall(text))
    given = set(" ".join(GIVEN.findall(text)).split())
    lines, out, fenced, i = text.split("\n"), [], False, 0
    while i < len(lines):
        line, where = lines[i], f"{name}:{i + 1}"
        if line.lstrip().startswith("```"):
            fenced = not fenced
        if not fenced and TABLE.match(line):
            end, wanted, found, cells = check_table(root, lines, i, aliases, cache)
            errors += [f"{where}: {e}" for e in found]
            counts["cells"] += cells
            out += [line] + (wanted if write else lines[i + 1:end]) + lines[end:end + 1]
            i = end + 1
            continue
        out.append(line)
        i += 1
        if not fenced and not line.lstrip().startswith("```"):
            found, tied = check_line(root, line, aliases, given, cache)
            errors += [f"{where}: {e}" for e in found]
            counts["inline"] += tied
    return errors, counts, "\n".join(out)


def documents(root):
    names = ["README.md"] + sorted(str(p.relative_to(root)) for p in (root / "docs").rglob("*.md"))
    return [n for n in names if (root / n).is_file()]


def check_provenance(root):
    """Each group of a docs/**/data/*.json, and each table with numbers of its own, says where its
    numbers come from (provenance.source)."""
    errors = []
    for path in sorted((root / "docs").rglob("data/*.json")):
        data, name = json.loads(path.read_text()), path.relative_to(root)
        groups = [(g, b) for g, b in data.items() if g not in ("about", "files", "tables")]
        groups += [(f"tables.{t}", b) for t, b in data.get("tables", {}).items() if any(
            isinstance(v, (int, float)) for row in b.get("rows", []) for v in row.values())]
        for group, body in groups:
            if not isinstance(body, dict) or "source" not in body.get("provenance", {}):
                errors.append(f"{name}: '{group}' has no provenance.source")
    return errors


def edits(text):
    """Copies of text, each with one edit the check must catch."""
    fenced = False
    lines = text.split("\n")
    tied = cell = prose = None
    for i, line in enumerate(lines):
        if line.lstrip().startswith("```"):
            fenced = not fenced
        if fenced:
            continue
        m = DATA.search(re.sub(r"`[^`]*`", lambda c: " " * len(c.group()), line))
        if m and tied is None:
            digits = m.group(1)
            changed = digits[:-1] + ("1" if digits[-1] != "1" else "2")
            tied = (i, line[:m.start(1)] + changed + line[m.end(1):])
        n = TOKEN.search(lines[i + 3]) if TABLE.match(line) and i + 3 < len(lines) else None
        if n and cell is None:  # the first number of the table's first row
            cell = (i + 3, lines[i + 3][:n.start()] + "9" + lines[i + 3][n.start():])
        if prose is None and line.strip() and not line.startswith(("|", "<!--", "#", "!", "`")):
            prose = (i, line + " It took 4321.5 s.")
    for edit in (tied, cell, prose):
        if edit:
            copy = list(lines)
            copy[edit[0]] = edit[1]
            yield edit[0] + 1, "\n".join(copy)


def check_paper_table(root, mfstab):
    """figures/paper_table.md is what `mfstab paper-table` makes of the committed JSONs."""
    with tempfile.TemporaryDirectory() as work:
        out = pathlib.Path(work) / "paper_table.md"
        run = subprocess.run([mfstab, "paper-table", "--input-dir", "figures", "--output",
                              str(out)], cwd=root, capture_output=True, text=True)
        if run.returncode != 0:
            return [f"mfstab paper-table failed: {run.stderr.strip()}"]
        if out.read_text() != (root / "figures/paper_table.md").read_text():
            return ["figures/paper_table.md is not what `mfstab paper-table --input-dir figures` "
                    "makes of figures/*/paper_numbers.json (regenerate it)"]
    return []


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("root", type=pathlib.Path, help="the top of the checkout")
    parser.add_argument("--write", action="store_true", help="rewrite the generated tables")
    parser.add_argument("--mfstab", help="the program: also check figures/paper_table.md")
    args = parser.parse_args()
    root, cache = args.root.resolve(), {}
    errors, total, caught = check_provenance(root), {"inline": 0, "cells": 0}, 0
    if args.mfstab:
        errors += check_paper_table(root, args.mfstab)
    for name in documents(root):
        text = (root / name).read_text()
        found, counts, regenerated = check_document(root, name, text, cache, args.write)
        errors += found
        for k in total:
            total[k] += counts[k]
        if args.write and regenerated != text:
            (root / name).write_text(regenerated)
            print(f"rewrote the tables of {name}")
        if not args.write and not found:
            for line, edited in edits(text):
                if check_document(root, name, edited, cache)[0]:
                    caught += 1
                else:
                    errors.append(f"{name}:{line}: self-test: an edit here went unnoticed")
    for e in errors:
        print("FAILED: " + e)
    print(f"{len(documents(root))} documents: {total['inline']} numbers tied inline, "
          f"{total['cells']} numbers in generated tables; self-test: {caught} edits caught; "
          f"{len(errors)} errors")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
