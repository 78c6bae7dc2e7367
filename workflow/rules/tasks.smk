# Pepper task sets: the training set and the held-out sets.


rule tasks:
    output:
        "results/tasks/{taskset}.h5",
    log:
        "logs/tasks/{taskset}.log",
    conda:
        "../envs/smmdesign.yaml"
    script:
        "../scripts/tasks.py"
