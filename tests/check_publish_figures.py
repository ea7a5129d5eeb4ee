#!/usr/bin/python3
"""scripts/publish_figures.py on a small checkout: what the main job leaves in figures/.

    /usr/bin/python3 tests/check_publish_figures.py ROOT     (ctest: publish_figures)

A git checkout with a sidecar (provenance and a timing), a paper_numbers.json with a timing row,
a CSV with a timing column and a speed chart; a pretend job then rewrites them with a new date,
git revision and timings, and changes one result. The published files must equal the committed
ones byte for byte where only provenance or timings moved, carry the new result with the old
timings where a result changed, and the run record must hold the job's own files. With
--update-reference the job's timings are committed, its provenance still not.
"""
import json
import pathlib
import shutil
import subprocess
import sys
import tempfile

FAILED = []


def check(what, condition):
    print(("ok: " if condition else "FAILED: ") + what)
    if not condition:
        FAILED.append(what)


def write_json(path, doc):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(doc, indent=2) + "\n")


def committed_state(fig):
    write_json(fig / "a/side.csv.json", {"seconds": 1.5, "verdict_counts": {"stable": 10}})
    write_json(fig / "a/paper_numbers.json", {"rows": [
        {"quantity": "meshfree time, 400 particles", "ours": 2.0, "paper": 10},
        {"quantity": "l2 error", "ours": 0.25, "paper": None}]})
    (fig / "a/convergence.csv").write_text("crack_rule,particles,l2,seconds\nd,400,0.25,2.0\n"
                                           "d,900,0.125,4.0\n")
    (fig / "a/speed_accuracy.svg").write_text("<svg>committed</svg>\n")
    (fig / "a/picture.svg").write_text("<svg>result 1</svg>\n")


def pretend_job(fig):
    """A rerun: new provenance and timings everywhere, the 900-particle error and a picture
    changed."""
    write_json(fig / "a/side.csv.json", {"created_utc": "2026-02-02T00:00:00Z",
                                          "git_revision": "bbbbbbb", "seconds": 9.5,
                                          "verdict_counts": {"stable": 10}})
    write_json(fig / "a/paper_numbers.json", {"rows": [
        {"quantity": "meshfree time, 400 particles", "ours": 7.0, "paper": 10},
        {"quantity": "l2 error", "ours": 0.25, "paper": None}]})
    (fig / "a/convergence.csv").write_text("crack_rule,particles,l2,seconds\nd,400,0.25,8.0\n"
                                           "d,900,0.120,9.0\nd,1600,0.1,16.0\n")
    (fig / "a/speed_accuracy.svg").write_text("<svg>this run</svg>\n")
    (fig / "a/picture.svg").write_text("<svg>result 2</svg>\n")


def run(root, *args):
    subprocess.run(["/usr/bin/python3", str(root / "scripts/publish_figures.py"), *args],
                   check=True, capture_output=True)


def job(root, repo, *flags):
    fig, record = repo / "figures", repo / "figures/run_record"
    run(root, "keep", str(fig), str(record))
    pretend_job(fig)
    run(root, "publish", str(fig), str(record), *flags)
    return fig, record


def main(root):
    with tempfile.TemporaryDirectory() as tmp:
        repo = pathlib.Path(tmp) / "clone"
        committed_state(repo / "figures")
        (repo / ".gitignore").write_text("/figures/run_record/\n")
        git = ["git", "-C", str(repo)]
        subprocess.run(git + ["init", "-q"], check=True)
        subprocess.run(git + ["add", "."], check=True)
        subprocess.run(git + ["-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "c"],
                       check=True)
        before = {p: (repo / "figures" / p).read_bytes()
                  for p in ("a/side.csv.json", "a/paper_numbers.json", "a/speed_accuracy.svg")}
        fig, record = job(root, repo)
        status = subprocess.run(git + ["status", "--porcelain", "--untracked-files=all"],
                                check=True, capture_output=True, text=True).stdout.split("\n")
        changed = sorted(line[3:] for line in status if line)
        check("only the changed results differ from the committed files (%s)" % changed,
              changed == ["figures/a/convergence.csv", "figures/a/picture.svg"])
        for p, data in before.items():
            check(p + ": a new date, revision or timing alone leaves it byte for byte",
                  (fig / p).read_bytes() == data)
        check("the changed row has its new result and, named by its identity columns, keeps its "
              "committed timing, as the unchanged row does; a new row has this run's",
              (fig / "a/convergence.csv").read_text() ==
              "crack_rule,particles,l2,seconds\nd,400,0.25,2.0\nd,900,0.120,4.0\n"
              "d,1600,0.1,16.0\n")
        side = json.loads((record / "run/a/side.csv.json").read_text())
        check("the run record holds this run's date, revision and seconds",
              (side["created_utc"], side["git_revision"], side["seconds"]) ==
              ("2026-02-02T00:00:00Z", "bbbbbbb", 9.5))
        check("... and this run's speed chart",
              (record / "run/a/speed_accuracy.svg").read_text() == "<svg>this run</svg>\n")

        fig, record = job(root, repo, "--update-reference")
        side = json.loads((fig / "a/side.csv.json").read_text())
        check("--update-reference commits this run's timings", side.get("seconds") == 9.5)
        check("... but never its date or revision",
              "created_utc" not in side and "git_revision" not in side)
        rows = json.loads((fig / "a/paper_numbers.json").read_text())["rows"]
        check("... nor keeps an old timing row", rows[0]["ours"] == 7.0)
        check("... and this run's speed chart",
              (fig / "a/speed_accuracy.svg").read_text() == "<svg>this run</svg>\n")
        shutil.rmtree(record)
    return 1 if FAILED else 0


if __name__ == "__main__":
    sys.exit(main(pathlib.Path(sys.argv[1]).resolve()))
