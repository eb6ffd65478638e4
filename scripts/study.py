#!/usr/bin/env python3
"""The one runner of the studies behind the generated tables in docs/ (studies/*.yaml; the schema is
studies/README.md): each study's trainings and evaluations with resume and skip, then its tables, each
stamped with the command that made it and the commit of the binary that ran.

  scripts/study.py studies/NAME.yaml [--out DIR] [--dry-run]

EXPLORE_BIN (default ./build/explore) is the binary, THREADS (default 0: every core) its --threads. A
finished run is kept: a training whose training.json has every planned iteration, an evaluation with
a results.json. An interrupted training continues (explore train --resume), an interrupted evaluation
resumes from its eval_checkpoint. --dry-run prints the commands of the runs still to do and runs
nothing. A malformed study is refused with one line naming the file and the key (exit 2); a run or a
table script that fails stops the study with one line naming it (exit 1).
Needs PyYAML (Debian's python3-yaml)."""
import argparse
import glob
import itertools
import json
import os
import re
import shlex
import shutil
import subprocess
import sys

import yaml

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
# `lists`: named lists the study's grids share, as YAML anchors (lists: {presets: &presets [...]}).
STUDY_KEYS = {"about", "out", "vars", "lists", "runs", "tables", "copies"}
RUN_KINDS = ("train", "eval", "oracle_gap", "pick_iteration", "command", "copy")
RUN_KEYS = {"name", "for", "needs", "when", "out", "reuse", "timed", "done", "fresh", *RUN_KINDS}
KIND_KEYS = {
    "train": {"config", "set", "binary", "threads"},
    "eval": {"config", "set", "policies", "split", "html", "episodes", "test_log", "binary", "threads"},
    "oracle_gap": {"config", "set"},
    "pick_iteration": {"from", "window"},
    "command": {"argv", "creates", "env", "stdout"},
    "copy": {"from", "to"},
}
TABLE_KEYS = {"script", "args", "to", "for", "each"}
COPY_KEYS = {"from", "to", "for", "optional"}
# {name}, with filters: |first (the part before the first comma), |safe (as a file name)
NAME = re.compile(r"\{([a-z_][a-z0-9_]*)((?:\|[a-z]+)*)\}")
FILTERS = {"first": lambda v: v.split(",")[0], "safe": lambda v: re.sub(r"[^A-Za-z0-9_-]", "_", v),
           "left": lambda v: v.split("=", 1)[0], "right": lambda v: v.split("=", 1)[-1]}  # of LABEL=PATH


class StudyError(Exception):
    """A malformed study (exit 2)."""


class RunFailed(Exception):
    """A run or a table script that failed (exit 1)."""


def expand(value, values, where):
    """{name} in every string of `value` replaced by values[name] (an unknown name is an error)."""
    if isinstance(value, str):
        def one(m):
            if m.group(1) not in values:
                raise StudyError(f"{where}: unknown variable {{{m.group(1)}}}")
            v = values[m.group(1)]
            v = v() if callable(v) else str(v)
            for f in filter(None, m.group(2).split("|")):
                if f not in FILTERS:
                    raise StudyError(f"{where}: unknown filter |{f} (known: {', '.join(FILTERS)})")
                v = FILTERS[f](v)
            return v
        return NAME.sub(one, value)
    if isinstance(value, list):
        return [expand(v, values, where) for v in value]
    if isinstance(value, dict):
        return {k: expand(v, values, where) for k, v in value.items()}
    return value


def set_value(v):
    """A YAML value as explore's --set KEY=VALUE reads it."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, list):
        return "[" + ",".join(set_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ",".join(f"{k}: {set_value(x)}" for k, x in v.items()) + "}"
    return str(v)


def check_keys(mapping, allowed, where):
    if not isinstance(mapping, dict):
        raise StudyError(f"{where}: must be a mapping")
    for k in mapping:
        if k not in allowed:
            raise StudyError(f"{where}: unknown key '{k}' (known: {', '.join(sorted(allowed))})")


class Study:
    def __init__(self, path, out=None, dry_run=False, overrides=()):
        self.path = path
        self.dry_run = dry_run
        self._heuristics = None
        try:
            with open(path) as f:
                self.doc = yaml.safe_load(f)
        except OSError as e:
            raise StudyError(f"{path}: {e.strerror}")
        except yaml.YAMLError as e:
            raise StudyError(f"{path}: not valid YAML ({str(e).splitlines()[0]})")
        check_keys(self.doc, STUDY_KEYS, path)
        for key in ("out", "runs"):
            if key not in self.doc:
                raise StudyError(f"{path}: the key '{key}' is missing")
        self.bin = os.environ.get("EXPLORE_BIN", "./build/explore")
        self.threads = os.environ.get("THREADS", "0")
        rel = os.path.relpath(os.path.abspath(path), ROOT)
        self.command = (f"scripts/study.py {rel}" + (f" --out {out}" if out else "") +
                        "".join(f" --var {shlex.quote(o)}" for o in overrides))
        given = {}
        for o in overrides:
            k, eq, v = o.partition("=")
            if not eq or k not in (self.doc.get("vars") or {}):
                raise StudyError(f"--var {o}: not NAME=VALUE for a variable of {path} "
                                 f"({', '.join(self.doc.get('vars') or {}) or 'it has none'})")
            given[k] = v
        self.values = {"bin": self.bin, "threads": self.threads, "heuristics": self.heuristics,
                       "command": self.command}
        self.values["out"] = out or expand(self.doc["out"], self.values, f"{path}: out")
        for k, v in (self.doc.get("vars") or {}).items():
            if not re.fullmatch(r"[a-z_][a-z0-9_]*", str(k)):
                raise StudyError(f"{path}: vars: '{k}' is not a variable name (a-z, 0-9, _)")
            self.values[k] = expand(given.get(k, str(v)), self.values, f"{path}: vars.{k}")
        self.done_evals = []
        self.stdout_files = set()  # the files command runs' output went to in this invocation

    def heuristics(self):
        """The registry's heuristics, comma-separated (explore policies --kind heuristic --comma)."""
        if self._heuristics is None:
            self._heuristics = subprocess.run([self.bin, "policies", "--kind", "heuristic", "--comma"], check=True,
                                              capture_output=True, text=True, cwd=ROOT).stdout.strip()
        return self._heuristics

    def commit(self):
        """OUT/commit: the commit of the binary, written when the study starts (explore --version names it)."""
        path = os.path.join(ROOT, self.values["out"], "commit")
        if not os.path.exists(path):
            version = subprocess.run([self.bin, "--version"], check=True, capture_output=True, text=True,
                                     cwd=ROOT).stdout
            m = re.search(r"\(commit (.*)\)\s*$", version)
            if not self.dry_run:
                os.makedirs(os.path.dirname(path), exist_ok=True)
                with open(path, "w") as f:
                    f.write((m.group(1) if m else "unknown") + "\n")
            return m.group(1) if m else "unknown"
        with open(path) as f:
            return f.read().strip()

    def execute(self, cmd, time_record=None, env=None, stdout=None):
        """Runs cmd from the root; `env`: variables added; `stdout`: (path, lines regex, last only) keeps the
        lines of its output that match (all, or the last one) in a file, made afresh by the first run of
        this invocation that writes it and appended to by the others."""
        shown = " ".join(cmd)
        print(f"study: {shown}", flush=True)
        if self.dry_run:
            return
        if time_record:
            cmd = ["/usr/bin/time", "-v", "-o", time_record + ".tmp"] + cmd
        r = subprocess.run(cmd, cwd=ROOT, env=dict(os.environ, **(env or {})),
                           stdout=subprocess.PIPE if stdout else None, text=True)
        if r.returncode != 0:
            raise RunFailed(f"{self.path}: '{shown}' failed with exit status {r.returncode}")
        if stdout:
            path, pattern, last = stdout
            lines = [line for line in r.stdout.splitlines() if re.search(pattern, line)]
            if last:
                lines = lines[-1:]
            os.makedirs(os.path.dirname(os.path.join(ROOT, path)) or ROOT, exist_ok=True)
            with open(os.path.join(ROOT, path), "a" if path in self.stdout_files else "w") as f:
                f.writelines(line + "\n" for line in lines)
            self.stdout_files.add(path)
            print("".join(line + "\n" for line in lines), end="")
        if time_record:
            os.replace(os.path.join(ROOT, time_record + ".tmp"), os.path.join(ROOT, time_record))

    def runs(self):
        """Every run of the study, its `for` grid expanded: (where, values, entry)."""
        for i, entry in enumerate(self.doc["runs"] or []):
            where = f"{self.path}: runs[{i}]"
            check_keys(entry, RUN_KEYS, where)
            kinds = [k for k in RUN_KINDS if k in entry]
            if len(kinds) != 1:
                raise StudyError(f"{where}: needs exactly one of {', '.join(RUN_KINDS)}")
            if "name" not in entry:
                raise StudyError(f"{where}: the key 'name' is missing")
            axes = self.axes(entry.get("for"), self.values, where + ".for")
            for combo in itertools.product(*[v for _, v in axes]):
                yield where, self.combination(axes, combo), entry, kinds[0]

    @staticmethod
    def axes(grid, values, where):
        """A `for` or `each` grid as (variable, values) pairs: each a list, or a string of words (a
        variable such as "{presets}", expanded first)."""
        grid = grid or {}
        check_keys(grid, set(grid), where)
        return [(k, v if isinstance(v, list) else expand(str(v), values, where).split()) for k, v in grid.items()]

    def combination(self, axes, combo, base=None):
        """The study's values (or `base`) with one combination of a grid set; an element that is a
        mapping sets several variables at once (for: {cell: [{t: 12, b: 12}, ...]})."""
        values = dict(self.values if base is None else base)
        for (k, _), c in zip(axes, combo):  # a mapping's values may name the study's variables
            values.update({str(n): expand(str(x), values, f"{self.path}: for.{k}") for n, x in c.items()}
                          if isinstance(c, dict) else {k: str(c)})
        return values

    def run_all(self):
        commit = self.commit()
        self.values["commit"] = commit
        for where, values, entry, kind in self.runs():
            name = expand(entry["name"], values, where + ".name")
            where = f"{self.path}: run {name}"
            spec = entry[kind]
            check_keys(spec, KIND_KEYS[kind], where + "." + kind)
            spec = expand(spec, values, where)
            out = expand(entry.get("out", "{out}/" + name), values, where + ".out")
            # `when`: a variable's value; the run is left out where it is empty, "no" or "false".
            if "when" in entry and expand(str(entry["when"]), values, where + ".when").strip().lower() in ("", "no", "false"):
                continue
            # `fresh`: made again every time, its folder removed first (also when it is skipped below, so
            # that no older result stands in for it), as a check of the current models is.
            if entry.get("fresh", False) and not self.dry_run:
                shutil.rmtree(os.path.join(ROOT, out), ignore_errors=True)
            needs = expand(entry.get("needs") or [], values, where + ".needs")
            needs = [n for n in ([needs] if isinstance(needs, str) else needs) if n]  # an empty one: nothing needed
            missing = [n for n in needs if not os.path.exists(os.path.join(ROOT, n))]
            if missing:
                print(f"study: {name} skipped: {missing[0]} is absent", file=sys.stderr)
                continue
            getattr(self, "run_" + kind)(where, name, out, spec, entry, values)

    def common(self, spec, where):
        if "config" not in spec:
            raise StudyError(f"{where}: the key 'config' is missing (\"\" for every default)")
        sets = spec.get("set") or {}
        if isinstance(sets, str):  # words KEY=VALUE, in order (a variable that holds a run's overrides)
            words = sets.split()
            for w in words:
                if "=" not in w:
                    raise StudyError(f"{where}.set: '{w}' is not KEY=VALUE")
            return [x for w in words for x in ("--set", w)]
        check_keys(sets, set(sets), where + ".set")
        # A value that is empty once expanded is left out: a variable that is unset by default.
        return [x for k, v in sets.items() if v != "" for x in ("--set", f"{k}={set_value(v)}")]

    def run_train(self, where, name, out, spec, entry, values):
        sets = self.common(spec, where)
        full = os.path.join(ROOT, out)
        reuse = expand(entry.get("reuse"), values, where + ".reuse")
        if reuse and not os.path.exists(full) and os.path.exists(os.path.join(ROOT, reuse, "model.bin")):
            print(f"study: {name}: reusing {reuse}")
            if not self.dry_run:
                shutil.copytree(os.path.join(ROOT, reuse), full)
        timed = expand(entry.get("timed"), values, where + ".timed")
        if entry.get("fresh", False) and isinstance(timed, str):  # a timing: made again, its record too
            if not self.dry_run and os.path.exists(os.path.join(ROOT, timed)):
                os.remove(os.path.join(ROOT, timed))
        binary = spec.get("binary") or self.bin  # `binary`: another build for this run (an A/B timing)
        threads = str(spec.get("threads") or self.threads)  # `threads`: this run's own (a timing study's)
        fresh = [binary, "train"] + self.config_args(spec) + ["--out", out, "--threads", threads] + sets
        if isinstance(timed, dict):  # a shipped model's records: {time, commit, command} (models/README.md)
            check_keys(timed, {"time", "commit", "command"}, where + ".timed")
            if self.training_finished(full):
                return
            if os.path.exists(os.path.join(full, "config.json")):  # resumed: its time record stays unwritten
                self.execute([binary, "train", "--resume", out, "--threads", threads])
                return
            if not self.dry_run:
                for key, text in (("commit", values["commit"]),
                                  ("command", " ".join(["explore", "train", "--config", spec["config"]] + sets))):
                    if key in timed:
                        os.makedirs(os.path.dirname(os.path.join(ROOT, timed[key])), exist_ok=True)
                        with open(os.path.join(ROOT, timed[key]), "w") as f:
                            f.write(text + "\n")
            self.execute(fresh, time_record=timed.get("time"))
            return
        if timed:  # one uninterrupted run, timed whole: finished once its time record is there
            if os.path.exists(os.path.join(ROOT, timed)):
                return
            if not self.dry_run:
                shutil.rmtree(full, ignore_errors=True)
                os.makedirs(os.path.dirname(os.path.join(ROOT, timed)), exist_ok=True)
                stem = timed[:-len(".time")] if timed.endswith(".time") else timed
                with open(os.path.join(ROOT, stem + ".commit"), "w") as f:  # the binary's commit, beside its time
                    f.write(values["commit"] + "\n")
            self.execute(fresh, time_record=timed)
            return
        if self.training_finished(full):
            return
        if os.path.exists(os.path.join(full, "config.json")):
            self.execute([binary, "train", "--resume", out, "--threads", threads])
        else:
            self.execute(fresh)

    @staticmethod
    def config_args(spec):
        """--config FILE, or nothing for config: "" (every default)."""
        return ["--config", str(spec["config"])] if spec["config"] else []

    @staticmethod
    def training_finished(full):
        """A training with a model.bin and every planned iteration done (training.json)."""
        progress = os.path.join(full, "training.json")
        if not (os.path.exists(progress) and os.path.exists(os.path.join(full, "model.bin"))):
            return False
        with open(progress) as f:
            j = json.load(f)
        return j.get("iterations_done") == j.get("iterations_planned")

    def run_copy(self, where, name, out, spec, entry, values):
        """A file copied (a trained model into models/), every time the study runs."""
        src, dst = spec.get("from"), spec.get("to")
        if not src or not dst:
            raise StudyError(f"{where}.copy: needs from and to")
        print(f"study: copy {src} {dst}")
        if self.dry_run:
            return
        if not os.path.exists(os.path.join(ROOT, src)):
            raise RunFailed(f"{where}: {src} does not exist")
        os.makedirs(os.path.dirname(os.path.join(ROOT, dst)) or ROOT, exist_ok=True)
        shutil.copyfile(os.path.join(ROOT, src), os.path.join(ROOT, dst))

    def run_eval(self, where, name, out, spec, entry, values):
        sets = self.common(spec, where)
        if "policies" in spec:
            policies = spec["policies"]
            policies = ",".join(policies) if isinstance(policies, list) else str(policies)
            sets += ["--set", f"policies=[{policies}]"]
        self.done_evals.append(name)
        # `done`: the file whose presence means finished (default results.json; report.md, written last,
        # for a test look that must leave its report)
        if not entry.get("fresh", False) and os.path.exists(os.path.join(ROOT, out, expand(entry.get("done", "results.json"), values, where))):
            return
        cmd = [spec.get("binary") or self.bin, "eval"] + self.config_args(spec) + [
            "--out", out, "--threads", str(spec.get("threads") or self.threads)]
        if "split" in spec:
            cmd += ["--split", str(spec["split"])]
        if not spec.get("html", False):
            cmd.append("--no-html")
        if spec.get("episodes", False):
            cmd.append("--episodes")
        if spec.get("test_log"):
            cmd += ["--test-log", str(spec["test_log"])]
        # `timed: PATH`: /usr/bin/time -v's record of the evaluation (a timing study, with fresh: true)
        timed = expand(entry.get("timed"), values, where + ".timed")
        if timed and not self.dry_run:
            os.makedirs(os.path.dirname(os.path.join(ROOT, timed)) or ROOT, exist_ok=True)
        self.execute(cmd + sets, time_record=timed or None)

    def run_command(self, where, name, out, spec, entry, values):
        """A program of the repository (a data fetcher, a map converter): argv[0] relative to the root,
        run unless `creates` exists already."""
        if not isinstance(spec.get("argv"), list) or not spec["argv"]:
            raise StudyError(f"{where}.command: argv must be a non-empty list")
        creates = spec.get("creates")
        if creates and os.path.exists(os.path.join(ROOT, creates)):
            return
        if creates and not self.dry_run:
            os.makedirs(os.path.dirname(os.path.join(ROOT, creates)) or ROOT, exist_ok=True)
        argv = [str(a) for a in spec["argv"]]
        if argv[0] == "python3":
            argv[0] = sys.executable
        env = spec.get("env") or {}
        check_keys(env, set(env), where + ".command.env")
        out = spec.get("stdout")
        if out is not None:  # {to, lines (a regular expression, default every line), last}
            check_keys(out, {"to", "lines", "last"}, where + ".command.stdout")
            if not out.get("to"):
                raise StudyError(f"{where}.command.stdout: needs to")
            out = (out["to"], out.get("lines", ""), bool(out.get("last", False)))
        self.execute(argv, env={k: str(v) for k, v in env.items()}, stdout=out)

    def run_oracle_gap(self, where, name, out, spec, entry, values):
        """explore oracle-gap (the oracle against the exact optimum), finished once oracle_gap.json is there."""
        sets = self.common(spec, where)
        if os.path.exists(os.path.join(ROOT, out, "oracle_gap.json")):
            return
        self.execute([self.bin, "oracle-gap", "--config", spec["config"], "--out", out, "--threads", self.threads] + sets)

    def run_pick_iteration(self, where, name, out, spec, entry, values):
        """The iteration whose validation mean, averaged over a window of the iterations before it,
        is highest (the earliest on a tie), copied to OUT/model.bin."""
        src = os.path.join(ROOT, spec["from"])
        window = int(spec.get("window", 1))
        print(f"study: {name}: the best window of {window} iterations of {spec['from']}")
        if self.dry_run:
            return
        with open(os.path.join(src, "training.json")) as f:
            it = [r["validation"]["mean"] for r in json.load(f)["iterations"]]
        score = [sum(it[max(0, k - window + 1):k + 1]) / len(it[max(0, k - window + 1):k + 1]) for k in range(len(it))]
        best = max(range(len(it)), key=lambda k: (score[k], -k)) + 1
        os.makedirs(os.path.join(ROOT, out), exist_ok=True)
        shutil.copyfile(os.path.join(src, "models", f"iter_{best:03d}.model"), os.path.join(ROOT, out, "model.bin"))

    def tables(self):
        env = dict(os.environ, STUDY_COMMAND=self.command, STUDY_COMMIT=self.values["commit"])
        for i, t, values in self.grid("tables", TABLE_KEYS):
            where = f"{self.path}: tables[{i}]"
            if "script" not in t:
                raise StudyError(f"{where}: the key 'script' is missing")
            args = []
            each = self.axes(t.get("each"), values, where + ".each")
            # The variables `each` sets: an axis's name, or the keys of its mapping elements.
            each_names = {str(n) for k, v in each for n in ({k} if not v or not isinstance(v[0], dict) else v[0])}
            for a in t.get("args") or []:  # "*{name}": its words, one argument each; *{evals}: the evaluations run
                a = str(a)
                if a == "*{evals}":
                    args += self.done_evals
                elif a.startswith("*"):
                    args += expand(a[1:], values, where).split()
                elif each and any(re.search(r"\{" + n + r"(\|[a-z]+)*\}", a) for n in each_names):
                    # once per combination of `each` (a mapping element sets several variables)
                    args += [expand(a, self.combination(each, c, values), where)
                             for c in itertools.product(*[v for _, v in each])]
                else:
                    args.append(expand(a, values, where))
            cmd = [sys.executable, os.path.join(ROOT, expand(t["script"], values, where))] + args
            to = expand(t.get("to"), values, where + ".to")
            print(f"study: table {' '.join(cmd[1:])}" + (f" > {to}" if to else ""), flush=True)
            if self.dry_run:
                continue
            r = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True)
            if r.returncode != 0:
                last = r.stderr.strip().splitlines()[-1:] or [f"exit status {r.returncode}"]
                raise RunFailed(f"{where}: {t['script']} failed: {last[0]}")
            if to == "-":  # printed, not kept
                print(r.stdout, end="")
            elif to:
                path = os.path.join(ROOT, to)
                os.makedirs(os.path.dirname(path), exist_ok=True)
                with open(path + ".tmp", "w") as f:
                    f.write(r.stdout)
                os.replace(path + ".tmp", path)
                print(f"study: wrote {to}")
        for i, c, values in self.grid("copies", COPY_KEYS):
            where = f"{self.path}: copies[{i}]"
            src, dst = expand(c["from"], values, where), expand(c["to"], values, where)
            if "*" in src:  # a pattern: its first match in name order
                matches = sorted(glob.glob(os.path.join(ROOT, src)))
                src = os.path.relpath(matches[0], ROOT) if matches else src
            if self.dry_run:
                print(f"study: copy {src} {dst}")
                continue
            if not os.path.exists(os.path.join(ROOT, src)):
                if c.get("optional", False):
                    continue
                raise RunFailed(f"{where}: {src} does not exist")
            os.makedirs(os.path.dirname(os.path.join(ROOT, dst)), exist_ok=True)
            shutil.copyfile(os.path.join(ROOT, src), os.path.join(ROOT, dst))

    def grid(self, key, allowed):
        """The entries of tables or copies, each once per combination of its `for` grid."""
        for i, entry in enumerate(self.doc.get(key) or []):
            check_keys(entry, allowed, f"{self.path}: {key}[{i}]")
            axes = self.axes(entry.get("for"), self.values, f"{self.path}: {key}[{i}].for")
            for combo in itertools.product(*[v for _, v in axes]):
                yield i, entry, self.combination(axes, combo)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("study", help="studies/NAME.yaml")
    p.add_argument("--out", help="the study's output folder (default: its `out`)")
    p.add_argument("--dry-run", action="store_true", help="print the commands of the runs still to do")
    p.add_argument("--var", action="append", default=[], metavar="NAME=VALUE", help="set one of the study's vars")
    a = p.parse_args()
    try:
        study = Study(a.study, a.out, a.dry_run, a.var)
        study.run_all()
        study.tables()
    except StudyError as e:
        print(f"study: {e}", file=sys.stderr)
        return 2
    except RunFailed as e:
        print(f"study: {e}", file=sys.stderr)
        return 1
    except subprocess.CalledProcessError as e:
        print(f"study: {' '.join(e.cmd)} failed with exit status {e.returncode}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
