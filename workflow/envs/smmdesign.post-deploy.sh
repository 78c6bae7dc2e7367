#!/usr/bin/env bash
# Install the smmdesign package of this repository into the rule environment. Snakemake runs
# this once after creating the environment, from the working directory: the repository root.
set -euo pipefail
python -m pip install --no-deps --no-build-isolation .
