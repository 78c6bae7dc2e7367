"""Arm–arm pairing: which samples of two arms' feasible sets can be held together without the
arms touching (arm_arm.py; the compiled bounding-tree traversal in arm_arm_kernel.py)."""
