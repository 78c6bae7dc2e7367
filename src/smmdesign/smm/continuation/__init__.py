"""Numerical continuation of the self-motion manifold of any serial 7-revolute chain: settings
and driver (tracer.py), the per-target seeds and components (continuation_kernel.py), one
predictor-corrector curve (curve_kernel.py) and the chain's kinematics (chain_kernel.py)."""
