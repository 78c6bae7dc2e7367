# Software of every rule, for `snakemake --sdm conda`. The smmdesign package itself is installed
# into the environment from this repository by smmdesign.post-deploy.sh.
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python >=3.11
  - numpy >=2.0
  - scipy >=1.11
  - pybullet >=3.2.6
  - h5py >=3.10
  - pandas >=2.1
  - seaborn >=0.13
  - pyswarms >=1.3
  - qpsolvers >=4.0
  - quadprog >=0.1.12
  - pyyaml >=6
  - jsonschema >=4
  - pip
