"""smmdesign: where to mount robot arms, scored on exact self-motion manifolds."""

__version__ = "0.1.0"
