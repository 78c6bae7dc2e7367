# The design landscape over the paper's whole grid (18.2 M designs), for a SLURM cluster:
#   snakemake --profile profiles/slurm --configfile config/landscape_full.yaml
# Only the keys that differ from config/config.yaml. The sweep's step is the grid's own step;
# 1000 shards of 18,200 designs (about 20 min each on one core at ~0.07 s per design with the
# arm-arm check; the docs' results page gives the measured cost).

landscape:
  step: {x: 0.025, y: 0.025, z: 0.025, pitch_deg: 5.0, camber_deg: 5.0}
  shards: 1000
