#!/usr/bin/python3
"""scripts/reproduce.py at its smoke preset, in a temporary OUT (issue 14, deliverable 4):

  1. the whole chain runs end to end and writes the manifest the report generator reads;
  2. run again, every stage is skipped;
  3. one stage's config changed (--set analysis.epochs=...): that stage runs again, the stages
     before it are skipped, and of those after it the ones that consume its outputs run again
     (report) while the others (adaptation) are skipped; the old analysis is kept, moved aside;
  4. a failing tool (an unknown key in the expert's learner config) ends the pipeline with exit
     status 1, a message naming the stage, the command and the log, and leaves the earlier
     stages' outputs intact;
  5. the pipeline SIGKILLed (its whole process group) in the middle of the expert stage, after the
     first checkpoint, resumes the trainer from that checkpoint when started again and completes;
  6. --jobs 2 trains two seeds at once, each pinned to its own CPU; Ctrl-C stops both with a
     checkpoint (exit status 130) and the next run resumes them and completes the stage.

  /usr/bin/python3 test/pipeline/test_reproduce.py [--keep] [--bin DIR]

Exit status 0 when every check passes. ~4-6 minutes on the 2-core VM.
"""
import argparse
import glob
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
SCRIPT = os.path.join(ROOT, "scripts", "reproduce.py")
STAGES = ["gait", "expert", "expert_eval", "demos", "ipmd", "irl_eval", "irl_bags", "analysis", "adaptation",
          "report"]
failures = []


def check(ok, what):
    print("  [%s] %s" % ("ok" if ok else "FAIL", what), flush=True)
    if not ok:
        failures.append(what)
    return ok


def run(args, out_file, timeout=900):
    """runs reproduce.py in its own process group; returns (rc, output, seconds)"""
    t = time.time()
    with open(out_file, "w") as f:
        p = subprocess.Popen([sys.executable, SCRIPT, "--progress-every", "60"] + args, stdout=f,
                             stderr=subprocess.STDOUT, cwd=ROOT, start_new_session=True)
        try:
            rc = p.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()
            rc = "timeout"
    with open(out_file) as f:
        text = f.read()
    return rc, text, time.time() - t


def stage_actions(text):
    """stage -> 'skipped' | 'ran' | 'not found' from the console lines"""
    acts = {}
    for st in STAGES:
        if re.search(r"\d+/10 %s: done, skipped" % st, text):
            acts[st] = "skipped"
        elif re.search(r"\d+/10 %s: done in" % st, text):
            acts[st] = "ran"
        elif st == "report" and "make_report.py not found" in text:
            acts[st] = "not found"
        else:
            acts[st] = "none"
    return acts


def group_members(pgid):
    """live (not zombie) processes of a process group, with their command lines"""
    found = []
    for d in os.listdir("/proc"):
        if not d.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % d) as f:
                fields = f.read().rsplit(")", 1)[1].split()
            with open("/proc/%s/cmdline" % d, "rb") as f:
                cmd = f.read().replace(b"\0", b" ").decode(errors="replace").strip()
        except OSError:
            continue
        if int(fields[2]) == pgid and fields[0] != "Z":
            found.append("%s %s %s" % (d, fields[0], cmd[:120]))
    return found


def load(path):
    with open(path) as f:
        return yaml.safe_load(f)


def resolve(p):
    return p if os.path.isabs(p) else os.path.join(ROOT, p)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--keep", action="store_true", help="keep the temporary folder")
    ap.add_argument("--bin", help="folder of the tools (reproduce.py --bin)")
    a = ap.parse_args()
    extra = ["--bin", a.bin] if a.bin else []
    tmp = tempfile.mkdtemp(prefix="test_reproduce_")
    out, out2 = os.path.join(tmp, "out"), os.path.join(tmp, "out_kill")
    have_report = os.path.exists(os.path.join(ROOT, "scripts", "make_report.py"))
    print("test_reproduce: temporary folder %s; make_report.py %s" % (tmp, "present" if have_report else "absent"))
    t_all = time.time()
    try:
        # 0 ------------------------------------------------------------------------------------
        print("0. every shipped preset loads (--list on an empty folder)", flush=True)
        for preset in ("small", "paper"):
            rc_p = subprocess.run([sys.executable, SCRIPT, "--preset", preset, "--out", os.path.join(tmp, preset),
                                   "--list"] + extra, capture_output=True, text=True, timeout=120)
            check(rc_p.returncode == 0 and all(re.search(r"^%s\s+missing" % st, rc_p.stdout, re.M) for st in STAGES),
                  "preset %s loads and lists every stage as missing (exit %d)%s"
                  % (preset, rc_p.returncode, "" if rc_p.returncode == 0 else ": " + rc_p.stderr[-500:]))
        # 1 ------------------------------------------------------------------------------------
        print("1. smoke preset end to end", flush=True)
        rc, text, secs = run(["--preset", "smoke", "--out", out] + extra, os.path.join(tmp, "run1.txt"))
        print("   first run: %.0f s" % secs)
        if not check(rc == 0, "the first run exits 0 (got %s)" % rc):
            print(text[-4000:])
            return 1
        acts = stage_actions(text)
        check(all(acts[s] == "ran" for s in STAGES[:-1]), "every stage ran: %s" % acts)
        check(acts["report"] == ("ran" if have_report else "not found"), "report: %s" % acts["report"])
        m = load(os.path.join(out, "manifest.yaml"))
        pipe = m.get("pipeline") or {}
        check(all(k in pipe for k in ("preset", "commit", "machine", "started")) and pipe["preset"] == "smoke",
              "manifest pipeline: preset, commit, machine, started")
        st = m.get("stages") or {}
        for name in ("expert", "ipmd"):
            e = st.get(name) or {}
            seeds = e.get("seeds") or {}
            check(len(seeds) >= 3 and "wall_seconds" in e and "samples" in e, "%s: >= 3 seeds, wall_seconds, samples"
                  % name)
            keys = ["policy", "metrics", "eval", "run_dir"] + (["reward"] if name == "ipmd" else [])
            check(all(all(seeds[s].get(k) and os.path.exists(resolve(seeds[s][k])) for k in keys) for s in seeds),
                  "%s: every seed's %s exist" % (name, ", ".join(keys)))
        ratio = (st.get("irl_eval") or {}).get("ratio") or {}
        check(len(ratio.get("per_seed") or {}) >= 3 and isinstance(ratio.get("mean"), float)
              and isinstance(ratio.get("ci95"), float), "irl_eval: ratio per seed, mean, ci95 (%s)" % ratio)
        an = st.get("analysis") or {}
        check(len(an.get("seeds") or {}) >= 3 and all(os.path.exists(resolve(v["ranking"]))
                                                        and os.path.isdir(resolve(v["dir"]))
                                                        for v in an["seeds"].values()),
              "analysis: every seed's dir and ranking.csv")
        rc_path = an.get("rank_correlation")
        corr = load(resolve(rc_path)) if rc_path and os.path.exists(resolve(rc_path)) else {}
        check(all(-1.0 <= (corr.get("levels", {}).get(lv, {}).get("mean") or 9) <= 1.0 for lv in ("group", "dimension")),
              "analysis: Spearman rank correlation per level in [-1, 1]")
        ad = st.get("adaptation") or {}
        check(bool(ad.get("dir")) and len(ad.get("runs") or []) >= 1 and all(
            os.path.exists(resolve(r["evaluation"])) for r in ad["runs"]), "adaptation: dir and evaluated runs")
        for s in STAGES[:-1]:
            rec = load(os.path.join(out, s, "STAGE.yaml"))
            ok = rec.get("status") == "done" and all(
                len(v.get("sha256", "")) == 64 for v in (rec.get("inputs") or {}).values()) and all(
                len(v.get("sha256", "")) == 64 for v in (rec.get("binaries") or {}).values()) and rec.get("binaries") \
                and rec.get("inputs") and "config" in rec
            check(ok, "%s/STAGE.yaml: done, input and binary sha256, config, commands" % s)
            check(os.path.exists(os.path.join(out, s, "log.txt")), "%s/log.txt exists" % s)
        check(re.search(r"expert: .*ETA", text) is not None, "console: progress with an ETA")

        # 2 ------------------------------------------------------------------------------------
        print("2. run again: every stage skipped", flush=True)
        rc, text, secs = run(["--preset", "smoke", "--out", out] + extra, os.path.join(tmp, "run2.txt"))
        print("   second run: %.1f s" % secs)
        acts = stage_actions(text)
        check(rc == 0, "the second run exits 0")
        check(all(acts[s] == "skipped" for s in STAGES[:-1]), "every stage skipped: %s" % acts)
        check(acts["report"] == ("skipped" if have_report else "not found"), "report: %s" % acts["report"])
        if any(acts[s] != "skipped" for s in STAGES[:-1]):
            print(text[-3000:])
        rc_l = subprocess.run([sys.executable, SCRIPT, "--preset", "smoke", "--out", out, "--list"] + extra,
                              capture_output=True, text=True, cwd=ROOT)
        check(rc_l.returncode == 0 and all(re.search(r"^%s\s+done" % s, rc_l.stdout, re.M) for s in STAGES[:-1]),
              "--list: every stage done")

        # 3 ------------------------------------------------------------------------------------
        print("3. the analysis stage's config changed", flush=True)
        epochs = int(load(os.path.join(ROOT, "config/pipeline/smoke.yaml"))["analysis"]["epochs"]) + 2
        rc_l = subprocess.run([sys.executable, SCRIPT, "--preset", "smoke", "--out", out, "--list", "--set",
                               "analysis.epochs=%d" % epochs] + extra, capture_output=True, text=True, cwd=ROOT)
        check(re.search(r"^analysis\s+stale", rc_l.stdout, re.M) is not None, "--list: analysis stale")
        rc, text, secs = run(["--preset", "smoke", "--out", out, "--set", "analysis.epochs=%d" % epochs] + extra,
                             os.path.join(tmp, "run3.txt"))
        print("   %.1f s" % secs)
        acts = stage_actions(text)
        check(rc == 0, "exits 0")
        i = STAGES.index("analysis")
        check(all(acts[s] == "skipped" for s in STAGES[:i]), "the stages before analysis skipped")
        check(acts["analysis"] == "ran", "analysis ran again")
        check(acts["adaptation"] == "skipped", "adaptation (reads no analysis output) skipped")
        if have_report:
            check(acts["report"] == "ran", "report (reads the analysis outputs) ran again")
        check(len(glob.glob(os.path.join(out, "analysis.superseded-*", "s0", "ranking.csv"))) == 1,
              "the previous analysis moved aside, not deleted")
        rec = load(os.path.join(out, "analysis", "STAGE.yaml"))
        check(rec["config"].get("epochs") == epochs, "the analysis record holds epochs %d" % epochs)

        # 4 ------------------------------------------------------------------------------------
        print("4. a failing tool", flush=True)
        rc, text, secs = run(["--preset", "smoke", "--out", out2, "--to", "expert", "--set",
                              "expert.learner.no_such_key=1"] + extra, os.path.join(tmp, "run4.txt"))
        check(rc == 1, "exit status 1 (got %s)" % rc)
        check("FAILED in stage 'expert'" in text and "command:" in text and "log:" in text and "hint:" in text,
              "the message names the stage, the command, the log and a hint")
        check("no_such_key" in text, "the log's last lines show the tool's message")
        check(os.path.exists(os.path.join(out2, "gait", "walk.traj")) and
              load(os.path.join(out2, "gait", "STAGE.yaml"))["status"] == "done", "the gait stage's outputs intact")

        # 5 ------------------------------------------------------------------------------------
        print("5. SIGKILL in the middle of the expert stage, then resume", flush=True)
        log5 = open(os.path.join(tmp, "run5.txt"), "w")
        p = subprocess.Popen([sys.executable, SCRIPT, "--preset", "smoke", "--out", out2, "--to", "expert"] + extra,
                             stdout=log5, stderr=subprocess.STDOUT, cwd=ROOT, start_new_session=True)
        gen = None
        deadline = time.time() + 300
        while time.time() < deadline and p.poll() is None:
            gens = glob.glob(os.path.join(out2, "expert", "s*", "checkpoints", "*", "MANIFEST.yaml"))
            if gens:
                gen = gens[0]
                break
            time.sleep(0.2)
        check(gen is not None, "a first checkpoint appeared (%s)" % gen)
        os.killpg(p.pid, signal.SIGKILL)
        p.wait()
        log5.close()
        alive = []
        for _ in range(50):  # SIGKILLed processes are gone once the kernel has reaped them
            alive = group_members(p.pid)
            if not alive:
                break
            time.sleep(0.1)
        check(not alive, "nothing of the killed pipeline's process group is left running %s" % alive)
        rec = load(os.path.join(out2, "expert", "STAGE.yaml"))
        check(rec["status"] == "running", "the expert record says running (interrupted)")
        rc_l = subprocess.run([sys.executable, SCRIPT, "--preset", "smoke", "--out", out2, "--list"] + extra,
                              capture_output=True, text=True, cwd=ROOT)
        check(re.search(r"^expert\s+partial", rc_l.stdout, re.M) is not None, "--list: expert partial")
        rc, text, secs = run(["--preset", "smoke", "--out", out2, "--to", "expert"] + extra,
                             os.path.join(tmp, "run6.txt"))
        print("   resumed run: %.0f s" % secs)
        check(rc == 0, "the resumed run exits 0 (got %s)" % rc)
        with open(os.path.join(out2, "expert", "log.txt")) as f:
            elog = f.read()
        check("resumed from" in elog, "the trainer's log says 'resumed from'")
        check(load(os.path.join(out2, "expert", "STAGE.yaml"))["status"] == "done", "the expert stage completed")
        run_dir = os.path.dirname(os.path.dirname(os.path.dirname(gen)))
        prov = load(os.path.join(run_dir, "provenance.yaml"))
        check(prov.get("resumed") is True and int(prov["samples"]) >= 2000, "%s: resumed, all samples"
              % os.path.basename(run_dir))
        with open(os.path.join(run_dir, "metrics.csv")) as f:
            steps = [int(line.split(",")[0]) for line in list(f)[1:] if line.strip()]
        check(steps == sorted(set(steps)), "metrics.csv holds every step once")

        # 6 ------------------------------------------------------------------------------------
        print("6. --jobs 2: the expert seeds side by side, Ctrl-C, then resume", flush=True)
        out3 = os.path.join(tmp, "out_jobs")
        log7 = open(os.path.join(tmp, "run7.txt"), "w")
        p = subprocess.Popen([sys.executable, SCRIPT, "--preset", "smoke", "--out", out3, "--to", "expert", "--jobs",
                              "2"] + extra, stdout=log7, stderr=subprocess.STDOUT, cwd=ROOT, start_new_session=True)
        both = False
        deadline = time.time() + 300
        while time.time() < deadline and p.poll() is None:
            runs = set(os.path.basename(os.path.dirname(os.path.dirname(os.path.dirname(g)))) for g in glob.glob(
                os.path.join(out3, "expert", "s*", "checkpoints", "*", "MANIFEST.yaml")))
            if len(runs) >= 2:
                both = True
                break
            time.sleep(0.2)
        check(both, "two seeds' trainers wrote checkpoints at the same time")
        p.send_signal(signal.SIGINT)
        try:
            rc = p.wait(timeout=180)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            rc = p.wait()
        log7.close()
        check(rc == 130, "Ctrl-C: exit status 130 (got %s)" % rc)
        check(not group_members(p.pid), "no trainer left running after Ctrl-C")
        with open(os.path.join(out3, "expert", "log.txt")) as f:
            cpus = re.findall(r"train_s\d+ on CPU (\S+),", f.read())
        if (os.cpu_count() or 1) >= 2:
            check(len(cpus) >= 2 and cpus[0] != cpus[1], "the two trainers ran pinned to different CPUs (%s)" % cpus)
        rc, text, secs = run(["--preset", "smoke", "--out", out3, "--to", "expert", "--jobs", "2"] + extra,
                             os.path.join(tmp, "run8.txt"))
        print("   resumed run: %.0f s" % secs)
        check(rc == 0, "the resumed --jobs 2 run exits 0 (got %s)" % rc)
        rec = load(os.path.join(out3, "expert", "STAGE.yaml"))
        check(rec["status"] == "done" and rec.get("parallel_jobs") == 2, "the record: done, parallel_jobs 2")
        seeds = load(os.path.join(ROOT, "config/pipeline/smoke.yaml"))["seeds"]
        provs = [load(os.path.join(out3, "expert", "s%d" % sd, "provenance.yaml")) for sd in seeds]
        check(all(int(pv.get("samples", 0)) >= 2000 for pv in provs), "every seed's trainer finished its samples")
        check(sum(bool(pv.get("resumed")) for pv in provs) >= 2, "the interrupted seeds resumed from checkpoints")
        check(all(os.path.exists(os.path.join(out3, "expert", "log.train_s%d.txt" % sd)) for sd in seeds),
              "each trainer wrote its own log")
    finally:
        print("test_reproduce: %.0f s in all" % (time.time() - t_all))
        if a.keep or failures:
            print("test_reproduce: kept %s" % tmp)
        else:
            shutil.rmtree(tmp, ignore_errors=True)
    if failures:
        print("test_reproduce: %d check(s) FAILED:\n  %s" % (len(failures), "\n  ".join(failures)))
        return 1
    print("test_reproduce: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
