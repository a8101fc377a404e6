#!/usr/bin/python3
"""Restart tests of `polydem` (tests/restart/CMakeLists.txt): each case interrupts a run in some way,
continues it with `polydem restart`, and requires the results to be bit for bit those of the
uninterrupted reference run (tests/mpi/same_results.py: final.h5, series.h5, cycles.csv).

    restart_cases.py CASE --polydem BIN --mpiexec MPIEXEC --work DIR --reference REF -- RUN_ARGS...

RUN_ARGS are `run DECK ...` as for the reference (without -o). Cases:
  midway A B T   run on A ranks, keep only the checkpoints up to the one nearest t = T (as if the
                 job had been killed after it), restart on B ranks (--ranks-any)
  kill N SEED    SIGKILL the run N times (at random moments, and every other time the moment a
                 checkpoint's temporary appears), restarting after each kill
  signal SIG NP  SIGTERM / SIGUSR1 (to mpiexec with NP > 1) after the first checkpoint: exit 3,
                 then restart
  walltime S     --walltime of S seconds: exit 3 before it, then restart
  corrupt        after a full run, corrupt the newest checkpoint (and truncate the next): the restart
                 names them and continues from the one before; with every checkpoint corrupted,
                 a clear error
  unwritable     a checkpoint that cannot be written: exit 1 naming it, the earlier checkpoint intact
  rerun          a new run in a directory holding an earlier run's checkpoints removes them
  clock          checkpoints every few wall-clock seconds ([checkpoint] every_minutes), 3 kept
"""
import argparse
import random
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import h5py

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "mpi"))
import same_results  # noqa: E402


def fail(msg):
    print(f"FAIL: {msg}")
    sys.exit(1)


class Runner:
    def __init__(self, a):
        self.polydem, self.mpiexec, self.work, self.ref, self.run_args = a.polydem, a.mpiexec, Path(a.work), a.reference, a.run_args

    def cmd(self, np, args):
        base = [self.polydem] + args
        return base if np == 1 else [self.mpiexec, "-n", str(np), "--oversubscribe"] + base

    def run(self, np=1, extra=(), check=None):
        return self.call(np, self.run_args + ["-o", str(self.work)] + list(extra), check)

    def restart(self, np=1, extra=(), check=None):
        return self.call(np, ["restart", str(self.work), "--ranks-any"] + list(extra), check)

    def call(self, np, args, check):
        p = subprocess.run(self.cmd(np, args), capture_output=True, text=True)
        if check is not None and p.returncode != check:
            print(p.stdout[-4000:], p.stderr[-4000:])
            fail(f"{' '.join(args[:2])} on {np} ranks: exit code {p.returncode}, expected {check}")
        return p

    def start(self, args, np=1):
        return subprocess.Popen(self.cmd(np, args), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)

    def same_as_reference(self):
        errors, _ = same_results.compare_dirs(Path(self.ref), self.work)
        # The snapshots and their index, when the reference has them.
        ref_index = Path(self.ref) / "snapshots.xmf"
        if ref_index.exists():
            mine = self.work / "snapshots.xmf"
            if not mine.exists() or mine.read_text() != ref_index.read_text():
                errors.append("snapshots.xmf differs")
            for snap in sorted((Path(self.ref) / "snapshots").glob("snap_*.h5")):
                other = self.work / "snapshots" / snap.name
                if not other.exists():
                    errors.append(f"{other} is missing")
                else:
                    same_results.compare_h5(snap, other, errors)
        if errors:
            fail("results differ from the uninterrupted run:\n  " + "\n  ".join(errors[:20]))
        print(f"same as {self.ref}")

    def checkpoints(self):
        return sorted((self.work / "checkpoints").glob("ckpt_*.h5"))


def drop_after(r, keep):
    """Removes the outputs and every checkpoint newer than `keep`, as a kill right after it would
    (the snapshots stay: the restart rewrites those after the checkpoint and the index)."""
    for name in ("final.h5", "series.h5", "cycles.csv", "snapshots.xmf"):
        (r.work / name).unlink(missing_ok=True)
    tag = keep.stem[5:]
    for p in (r.work / "checkpoints").iterdir():
        if p.suffix in (".h5", ".csv") and p.stem.split("_")[-1] > tag and not p.name.startswith("packing"):
            p.unlink()


def case_midway(r, a_np, b_np, t):
    r.run(a_np, check=0)
    ckpts = r.checkpoints()
    times = [h5py.File(p, "r").attrs["time"] for p in ckpts]
    keep = min(zip(ckpts, times), key=lambda x: abs(x[1] - t))[0]
    if keep == ckpts[-1]:
        fail(f"no checkpoint before the end near t = {t} (have {times})")
    drop_after(r, keep)
    if a_np != b_np:  # another rank count needs --ranks-any
        p = r.call(b_np, ["restart", str(r.work)], None)
        if p.returncode != 1 or "add --ranks-any" not in p.stderr:
            fail(f"a restart from {a_np} on {b_np} ranks without --ranks-any: exit {p.returncode}, {p.stderr[-800:]}")
    p = r.restart(b_np, check=0)
    if f"from {keep}" not in p.stdout:
        fail(f"the restart did not say it continued from {keep}")
    check_phase_table(p.stdout)
    r.same_as_reference()


def check_phase_table(out):
    """The restart's phase table counts its own steps: total us/step = its seconds / its steps
    (on several ranks the slowest rank's seconds)."""
    m = re.search(r"restart +from .* \(step (\d+),.*to step (\d+)", out)
    total = re.findall(r"^  total +(?:[0-9.]+ / [0-9.]+ / )?([0-9.]+) +[0-9.]+% +([0-9.]+)$", out, re.M)  # max
    if not m or not total:
        fail(f"no restart line or phase table in the restart's output:\n{out[-2000:]}")
    steps = int(m.group(2)) - int(m.group(1))
    seconds, per_step = float(total[-1][0]), float(total[-1][1])
    if abs(per_step - 1e6 * seconds / steps) > 0.02 * per_step + 0.01:
        fail(f"phase table: {per_step} us/step for {seconds} s over the restart's {steps} steps")


def case_kill(r, n, seed):
    rng = random.Random(seed)
    kills = write_kills = 0
    first = True
    while True:
        args = r.run_args + ["-o", str(r.work)] if first or not r.checkpoints() else ["restart", str(r.work)]
        first = False
        p = r.start(args)
        if kills < n:
            at_write = kills % 2 == 1
            t0, delay = time.time(), rng.uniform(0.3, 1.5)
            while p.poll() is None:
                tmp = list((r.work / "checkpoints").glob("ckpt_*.h5.tmp")) if at_write else []
                if tmp or (not at_write and time.time() - t0 > delay) or time.time() - t0 > 20:
                    p.send_signal(signal.SIGKILL)
                    kills += 1
                    write_kills += 1 if tmp else 0
                    print(f"kill {kills}: {'during a checkpoint write' if tmp else f'after {time.time() - t0:.2f} s'}")
                    break
                time.sleep(0.002)
        rc = p.wait()
        if rc == 0:
            break
        if rc != -signal.SIGKILL:
            fail(f"exit code {rc}: {p.stderr.read()[-3000:]}")
    # A fast machine may finish the run before all n kills: at least 3, one during a write.
    if kills < min(n, 3) or write_kills < 1:
        fail(f"the run finished after {kills} kills ({write_kills} during a write): make it longer")
    r.same_as_reference()


def case_signal(r, name, np):
    sig = getattr(signal, name)
    p = r.start(r.run_args + ["-o", str(r.work)], np)  # mpiexec forwards SIGUSR1 to its ranks
    t0 = time.time()
    while not r.checkpoints() and p.poll() is None and time.time() - t0 < 60:
        time.sleep(0.01)
    p.send_signal(sig)
    rc = p.wait()
    if rc != 3:
        fail(f"{name}: exit code {rc}, expected 3: {p.stderr.read()[-2000:]}")
    log = (r.work / "log.txt").read_text()
    if f"{name} received" not in log:
        fail(f"the log does not say {name} received")
    r.restart(np, check=0)
    r.same_as_reference()


def case_walltime(r, seconds):
    t0 = time.time()
    p = r.run(extra=["--walltime", f"00:00:{int(seconds):02d}"])
    took = time.time() - t0
    if p.returncode != 3:
        fail(f"--walltime: exit code {p.returncode}, expected 3: {p.stderr[-2000:]}")
    if took > seconds:
        fail(f"--walltime {seconds} s: it ran {took:.1f} s")
    if "--walltime limit" not in p.stdout:
        fail("the log does not name the walltime")
    print(f"stopped after {took:.1f} s of {seconds}")
    r.restart(check=0)
    r.same_as_reference()


def case_corrupt(r):
    r.run(check=0)
    ckpts = r.checkpoints()
    if len(ckpts) < 3:
        fail(f"need 3 checkpoints, have {len(ckpts)}")
    data = bytearray(ckpts[-1].read_bytes())
    for k in range(len(data) // 3, len(data) // 3 + 64):
        data[k] ^= 0xFF
    ckpts[-1].write_bytes(bytes(data))
    ckpts[-2].write_bytes(ckpts[-2].read_bytes()[:1000])  # truncated
    drop_after(r, ckpts[-1])  # the outputs go; the corrupted files stay
    p = r.restart(check=0)
    for bad in ckpts[-2:]:
        if f"skipping an unusable checkpoint: checkpoint '{bad}'" not in p.stdout + p.stderr:
            fail(f"the restart did not name the unusable {bad}:\n{p.stdout[-1500:]}\n{p.stderr[-1500:]}")
    if f"from {ckpts[-3]}" not in p.stdout:
        fail(f"the restart did not continue from {ckpts[-3]}")
    r.same_as_reference()
    for c in r.checkpoints():
        c.write_bytes(c.read_bytes()[:500])
    p = r.restart()
    if p.returncode != 1 or "no valid checkpoint" not in p.stderr:
        fail(f"with every checkpoint broken: exit {p.returncode}, {p.stderr[-1500:]}")
    print(p.stderr.strip().splitlines()[0])


def case_unwritable(r):
    ref = sorted((Path(r.ref) / "checkpoints").glob("ckpt_*.h5"))
    if len(ref) < 2:
        fail("the reference needs 2 checkpoints")
    # A directory (not empty) where a later checkpoint's temporary goes: it cannot be created. Made
    # once the run has written its first checkpoint (a new run clears DIR/checkpoints first).
    block = r.work / "checkpoints" / (ref[-2].name + ".tmp")
    proc = subprocess.Popen(r.cmd(1, r.run_args + ["-o", str(r.work)]), stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    t0 = time.time()
    while not r.checkpoints() and proc.poll() is None and time.time() - t0 < 60:
        time.sleep(0.005)
    block.mkdir(parents=True)
    (block / "x").write_text("in the way")
    out, err = proc.communicate()
    p = subprocess.CompletedProcess(proc.args, proc.returncode, out, err)
    if p.returncode != 1 or f"checkpoint '{r.work / 'checkpoints' / ref[-2].name}': cannot write it" not in p.stderr:
        fail(f"exit {p.returncode}, expected 1 naming the checkpoint: {p.stderr[-1500:]}")
    print(p.stderr.strip().splitlines()[-1][:300])
    (block / "x").unlink()
    block.rmdir()
    good = r.checkpoints()
    if not good or good[-1].name != ref[0].name or any(p.name >= ref[-2].name for p in good):
        fail(f"the checkpoints before the failed one are not all there, or a later one appeared: {good}")
    with h5py.File(good[-1], "r") as f, h5py.File(ref[0], "r") as g:
        if f.attrs["checksum"] != g.attrs["checksum"]:
            fail("the last good checkpoint is not the reference run's")
    r.restart(check=0)  # and the run continues from it once the way is clear
    r.same_as_reference()


def case_rerun(r):
    # A stale checkpoint "newer" than any of the run's own, as an earlier, longer run in the same
    # directory would leave: a new run removes it, so a restart cannot pick it up.
    stale = r.work / "checkpoints" / "ckpt_999999999999.h5"
    stale.parent.mkdir(parents=True)
    stale.write_bytes(b"an earlier run's")
    r.run(check=0)
    names = [p.name for p in r.checkpoints()]
    ref = [p.name for p in sorted((Path(r.ref) / "checkpoints").glob("ckpt_*.h5"))]
    if names != ref:
        fail(f"checkpoints {names}, expected the reference's {ref}")
    r.same_as_reference()


def case_clock(r):
    # Checkpoints by the wall clock only (every 0.02 min = 1.2 s; the run takes several seconds).
    r.run_args = r.run_args + ["--set", "checkpoint.every_time=0.0", "--set", "checkpoint.every_minutes=0.02"]
    p = r.run(check=0)
    written = [line for line in p.stdout.splitlines() if line.startswith("checkpoint ")]
    if len(written) < 3:
        fail(f"{len(written)} checkpoints by the clock (and the last), expected at least 3:\n" + "\n".join(written))
    print("\n".join(written))
    if len(r.checkpoints()) != 3:
        fail(f"keep = 3, but {len(r.checkpoints())} checkpoints are left")


def main():
    if "--" not in sys.argv:
        sys.exit(__doc__)
    cut = sys.argv.index("--")
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("params", nargs="*")
    ap.add_argument("--polydem", required=True)
    ap.add_argument("--mpiexec", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--reference", required=True)
    a = ap.parse_args(sys.argv[1:cut])
    a.run_args = sys.argv[cut + 1 :]
    subprocess.run(["rm", "-rf", a.work], check=True)
    r = Runner(a)
    c, p = a.case, a.params
    if c == "midway":
        case_midway(r, int(p[0]), int(p[1]), float(p[2]))
    elif c == "kill":
        case_kill(r, int(p[0]), int(p[1]))
    elif c == "signal":
        case_signal(r, p[0], int(p[1]))
    elif c == "walltime":
        case_walltime(r, float(p[0]))
    elif c == "corrupt":
        case_corrupt(r)
    elif c == "unwritable":
        case_unwritable(r)
    elif c == "rerun":
        case_rerun(r)
    elif c == "clock":
        case_clock(r)
    else:
        fail(f"unknown case {c}")


if __name__ == "__main__":
    main()
