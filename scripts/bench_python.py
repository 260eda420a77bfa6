"""Wall-clock benchmark of the Python module's sweeps (docs/performance.md, "Python and Dask").

    PYTHONPATH=build/python python3 scripts/bench_python.py [--reps 5] [--spec SPEC]

1. the same sweep through the CLI (`drogue sweep … --threads T`) and through drogue.sweep
   (threads=T, with output_dir so that both write the same three files), interleaved;
2. the same sweep on a Dask LocalCluster of 1 worker process and of 2 (threads_per_worker=1;
   the clusters are started before timing, so the times are the sweep's), interleaved.
Prints every repetition, the medians, their ratios and the load average before and after."""

import argparse
import os
import resource
import statistics
import subprocess
import tempfile
import time

import drogue

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
DEFAULT_SPEC = os.path.join(REPO, "python", "tests", "data", "fast_sweep.toml")


def timed(f):
    t = time.perf_counter()
    f()
    return time.perf_counter() - t


def cpu_of(f, child):
    """CPU seconds (user + system) of f: of its child process, or of this process."""
    if child:
        r = resource.getrusage(resource.RUSAGE_CHILDREN)
        f()
        s = resource.getrusage(resource.RUSAGE_CHILDREN)
        return s.ru_utime + s.ru_stime - r.ru_utime - r.ru_stime
    t = time.process_time()
    f()
    return time.process_time() - t


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--spec", default=DEFAULT_SPEC)
    p.add_argument("--reps", type=int, default=5)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--cli", default=os.path.join(REPO, "build", "tools", "drogue", "drogue"))
    p.add_argument("--skip-dask", action="store_true")
    p.add_argument("--skip-cli", action="store_true", help="only the Dask comparison")
    p.add_argument("--no-envelopes", action="store_true", help="metrics only, in both")
    a = p.parse_args()
    print(f"spec {a.spec}: {drogue._drogue.sweep_sample_count(a.spec)} samples; "
          f"load average before {os.getloadavg()}")
    out = tempfile.mkdtemp(prefix="drogue_bench_")

    env = not a.no_envelopes
    cli_cmd = [a.cli, "sweep", a.spec, "-o", os.path.join(out, "cli"), "--threads",
               str(a.threads), "-q", "--progress", "never", "--no-plots"]
    if not env:
        cli_cmd.append("--no-envelopes")

    def run_cli():
        subprocess.run(cli_cmd, check=True)

    def run_py():
        drogue.sweep(a.spec, threads=a.threads, envelopes=env, output_dir=os.path.join(out, "py"))

    cli, py, cli_cpu, py_cpu = [], [], [], []
    for r in range(0 if a.skip_cli else a.reps):
        cli.append(timed(run_cli))
        py.append(timed(run_py))
        cli_cpu.append(cpu_of(run_cli, True))
        py_cpu.append(cpu_of(run_py, False))
        print(f"  rep {r}: wall CLI {cli[-1]:.3f} s, Python {py[-1]:.3f} s; "
              f"CPU CLI {cli_cpu[-1]:.3f} s, Python {py_cpu[-1]:.3f} s")
    if cli:
        mc, mp = statistics.median(cli), statistics.median(py)
        print(f"CLI vs Python (threads={a.threads}): wall medians {mc:.3f} s / {mp:.3f} s, "
              f"Python/CLI = {mp / mc:.3f}; CPU medians {statistics.median(cli_cpu):.3f} s / "
              f"{statistics.median(py_cpu):.3f} s, Python/CLI = "
              f"{statistics.median(py_cpu) / statistics.median(cli_cpu):.3f}")

    if not a.skip_dask:
        import distributed
        clusters = {n: distributed.LocalCluster(n_workers=n, threads_per_worker=1,
                                                processes=True, dashboard_address=":0")
                    for n in (1, 2)}
        clients = {n: distributed.Client(c) for n, c in clusters.items()}
        for c in clients.values():  # warm: workers import drogue once
            drogue.dask_sweep(a.spec, c, chunk_size=60, envelopes=env)
        times = {1: [], 2: []}
        for r in range(a.reps):
            for n in (1, 2):
                times[n].append(timed(lambda: drogue.dask_sweep(a.spec, clients[n],
                                                                    envelopes=env)))
            print(f"  rep {r}: 1 worker {times[1][-1]:.3f} s, 2 workers {times[2][-1]:.3f} s")
        m1, m2 = statistics.median(times[1]), statistics.median(times[2])
        print(f"Dask LocalCluster: medians 1 worker {m1:.3f} s, 2 workers {m2:.3f} s, "
              f"speed-up {m1 / m2:.2f}x")
        for n in (1, 2):
            clients[n].close()
            clusters[n].close()
    print(f"load average after {os.getloadavg()}")


if __name__ == "__main__":
    main()
