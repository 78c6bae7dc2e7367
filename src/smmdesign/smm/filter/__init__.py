"""The Filter stage: joint limits, self-collision and obstacle clearance of sampled
configurations (numpy reference in clearance.py; compiled in filter_kernel.py with μ in
manipulability_kernel.py over the block layout of lanes.py; both applied by stage.py)."""
