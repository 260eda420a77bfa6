"""python3 -m drogue.dask_sweep SPEC --scheduler tcp://host:8786 -o DIR

The command-line entry of a Dask sweep: the outputs of `drogue sweep` (samples.csv,
summary.json, summary.txt, envelopes.csv, trajectories/) from a sweep run on the cluster's workers. Exit status as
`drogue sweep`: 0, 2 for an input error, 3 when samples failed."""

import argparse
import os
import sys

from drogue import _drogue
from drogue.distributed import dask_sweep


def main(argv=None):
    p = argparse.ArgumentParser(prog="python3 -m drogue.dask_sweep", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("spec", metavar="SPEC", help="dispersion spec (*.toml)")
    p.add_argument("--scheduler", required=True, help="Dask scheduler address, tcp://host:8786")
    p.add_argument("-o", "--output", default="out/sweep", help="output directory (created)")
    p.add_argument("--model", default="quaternion", help="quaternion, legacy or both")
    p.add_argument("--chunk-size", type=int, default=None, help="samples per Dask task")
    p.add_argument("-q", "--quiet", action="store_true", help="do not print summary.txt")
    p.add_argument("--no-envelopes", action="store_true", help="metrics only: no envelopes.csv")
    p.add_argument("--sensitivities", action="store_true",
                   help="exact derivatives at the base case (as drogue sweep)")
    p.add_argument("--keep", type=int, default=0,
                   help="trajectories of the K samples with the highest peak TENS")
    p.add_argument("--keep-index", default="", help="also keep these samples (I,J,...)")
    a = p.parse_args(argv)
    try:
        keep_index = [int(i) for i in a.keep_index.split(",") if i.strip()]
        samples, summary, _ = dask_sweep(a.spec, a.scheduler, a.chunk_size, a.model, a.output,
                                         not a.no_envelopes, a.sensitivities, a.keep, keep_index)
    except (_drogue.InputError, ValueError) as e:
        print(f"drogue dask_sweep: {e}", file=sys.stderr)
        return 2
    if not a.quiet:
        print(samples.attrs["summary_text"], end="")
    if summary["failed"]:
        print(f"drogue dask_sweep: {summary['failed']} of {summary['samples']} samples failed "
              f"(listed in {os.path.join(a.output, 'summary.txt')})", file=sys.stderr)
        return 3
    return 0


if __name__ == "__main__":
    sys.exit(main())
