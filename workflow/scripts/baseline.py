# Rule script: unpack the `snakemake` object and call smmdesign.study; stderr goes to the log.
# Everything sits under the __main__ guard: restart workers are spawned processes that
# re-import this file (as __mp_main__), where the injected `snakemake` object does not exist.
from smmdesign import study

if __name__ == "__main__":
    smk = snakemake  # noqa: F821  (injected by Snakemake)
    with study.logged(smk.log[0]):
        study.baseline(smk.config, smk.input.taskset, smk.output[0], threads=smk.threads)
