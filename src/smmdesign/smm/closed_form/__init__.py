"""The xArm7's closed-form self-motion manifold: for each q7 the 8 exact IK branches (ik.py,
compiled in ik_kernel.py), the adaptive q7 sweep (sweep.py, compiled in sweep_kernel.py) and the
linking of the samples into curves and components (link_kernel.py)."""
