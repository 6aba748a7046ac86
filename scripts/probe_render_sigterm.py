"""How often one SIGTERM fails to stop `symco render` (it should always stop, exit 130).

    python scripts/probe_render_sigterm.py [--runs 20]

Each run starts `symco render` (13 VelocityMap steps and the animation), sends one SIGTERM
at a random moment 1–6 s in, and counts the runs that did not exit with 130 within 15 s.
"""

from __future__ import annotations

import argparse
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=20, help="renders to interrupt (default 20)")
    ap.add_argument("--seed", type=int, default=0, help="seed of the signal moments")
    args = ap.parse_args(argv)
    rng = random.Random(args.seed)
    lost = sent = 0
    tmp = Path(tempfile.mkdtemp(prefix="symco-sigterm-"))
    try:
        for i in range(args.runs):
            out = tmp / str(i)
            cmd = [sys.executable, "-m", "symco_sumo.commands", "render", "--out", str(out)]
            cmd += ["--steps", "0,1,2,3,4,5,6,7,8,9,10,11,12", "--quiet"]
            proc = subprocess.Popen(
                cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                start_new_session=True,
            )  # fmt: skip
            time.sleep(rng.uniform(1.0, 6.0))
            if proc.poll() is not None:  # it finished first: no signal sent
                continue
            sent += 1
            proc.send_signal(signal.SIGTERM)
            try:
                rc = proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                proc.kill()
                rc = proc.wait()
            if rc != 130:
                lost += 1
                err = proc.stderr.read().decode(errors="replace") if proc.stderr else ""
                print(f"run {i}: exit {rc}; stderr: {err.strip()[-300:]}")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"signals sent: {sent}; not stopping the render: {lost}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
