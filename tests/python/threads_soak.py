"""8 Python threads use the module at once for a while: each renders a tiny frame, reads an EXR
and diffs two, over and over (CTest: python_threads_soak, label python-soak; docs/python.md).

Passes when every thread finished its last round (no deadlock: the test's own deadline is
well inside CTest's timeout), none raised, and the process's resident memory at the end is
within 10 % of what it was after the warm-up (no leak per call).

    PYTHONPATH=build/python /usr/bin/python3 tests/python/threads_soak.py [SECONDS] [THREADS]
"""

import gc
import os
import sys
import tempfile
import threading
import time
from pathlib import Path

import passforge

ROOT = Path(__file__).resolve().parents[2]
CORNELL = str(ROOT / "examples/cornell.json")
OUT = Path(os.environ.get("PASSFORGE_TEST_OUT") or tempfile.mkdtemp(prefix="pf-soak-")) / "soak"
SECONDS = float(sys.argv[1]) if len(sys.argv) > 1 else 60.0
THREADS = int(sys.argv[2]) if len(sys.argv) > 2 else 8
WARM_UP = min(15.0, SECONDS / 4)


def rss_kib():
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    raise RuntimeError("no VmRSS in /proc/self/status")


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    a, b = str(OUT / "a.exr"), str(OUT / "b.exr")
    passforge.render(CORNELL, output=a, resolution=(16, 12), samples=1)
    passforge.render(CORNELL, output=b, resolution=(16, 12), samples=1,
                     set={"lights.ceiling.intensity": 2.0})

    stop = threading.Event()
    rounds = [0] * THREADS
    finished = [False] * THREADS
    errors = []

    def work(index):
        try:
            while not stop.is_set():
                frame = passforge.render(CORNELL, resolution=(8, 6), samples=1, threads=1,
                                         progress=lambda done, total: None)
                assert frame["passes"]["beauty"].shape == (6, 8, 4)
                assert passforge.read(a)["passes"]["beauty"].shape == (12, 16, 4)
                assert passforge.diff(a, b)["status"] == "fail"
                assert passforge.diff(a, a)["status"] == "pass"
                rounds[index] += 1
            finished[index] = True
        except BaseException as e:  # noqa: B902 - any of them fails the soak
            errors.append((index, repr(e)))

    threads = [threading.Thread(target=work, args=(i,), daemon=True) for i in range(THREADS)]
    start = time.monotonic()
    for t in threads:
        t.start()
    time.sleep(WARM_UP)
    gc.collect()
    warm = rss_kib()
    warm_rounds = sum(rounds)
    time.sleep(max(0.0, SECONDS - WARM_UP))
    stop.set()
    deadline = time.monotonic() + 60  # a round takes well under a second
    for t in threads:
        t.join(max(0.0, deadline - time.monotonic()))
    gc.collect()
    end = rss_kib()
    elapsed = time.monotonic() - start
    total = sum(rounds)
    print(f"{THREADS} threads, {elapsed:.1f} s: {total} rounds (render + read + 2 diffs), "
          f"{total - warm_rounds} after the warm-up; VmRSS {warm} KiB after {WARM_UP:.0f} s, "
          f"{end} KiB at the end ({100.0 * (end - warm) / warm:+.1f} %)")
    failures = []
    if errors:
        failures.append(f"exceptions: {errors[:3]}")
    hung = [i for i, t in enumerate(threads) if t.is_alive()]
    if hung:
        failures.append(f"threads {hung} still running a minute after the stop (deadlock?)")
    if not errors and not all(finished):
        failures.append(f"threads {[i for i, f in enumerate(finished) if not f]} did not finish")
    if min(rounds) == 0:
        failures.append(f"a thread did no round: {rounds}")
    if end > warm * 1.10:
        failures.append(f"VmRSS grew {100.0 * (end - warm) / warm:.1f} % after the warm-up")
    for f in failures:
        print("FAIL:", f)
    # os._exit: a thread still hanging in the module would keep a normal exit waiting.
    sys.stdout.flush()
    os._exit(1 if failures else 0)


if __name__ == "__main__":
    main()
