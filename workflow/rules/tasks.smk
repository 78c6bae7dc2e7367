# Pepper task sets: the training set and the held-out sets.


rule tasks:
    output:
        res("tasks/{taskset}.h5"),
    params:
        # n_heldout says how many sets there are, not how one is drawn
        tasks=section("tasks", exclude=("n_heldout",)),
        ridge=section("environment.ridge"),
        code=code("tasks"),
    log:
        res("logs/tasks/{taskset}.log"),
    conda:
        "../envs/smmdesign.yaml"
    script:
        "../scripts/tasks.py"


rule expected_tasks:
    output:
        res("tasks/expected.h5"),
    params:
        tasks=section("tasks", exclude=("n_heldout",)),
        ridge=section("environment.ridge"),
        expected=section("optimizer.expected"),
        code=code("expected_tasks"),
    log:
        res("logs/tasks/expected.log"),
    conda:
        "../envs/smmdesign.yaml"
    script:
        "../scripts/tasks.py"
