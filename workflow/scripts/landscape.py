# Rule script: unpack the `snakemake` object and call smmdesign.study; stderr goes to the log.
from smmdesign.design import DesignSettings
from smmdesign.study.landscape_study import landscape
from smmdesign.study.rule_log import logged

smk = snakemake  # noqa: F821  (injected by Snakemake)

with logged(smk.log[0]):
    landscape(list(smk.input.shards), DesignSettings.from_config(smk.params.design),
              smk.output[0])
