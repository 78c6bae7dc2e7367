"""Exceptions of smmdesign: one base class; subclasses whose messages name the value."""

from __future__ import annotations


class SmmDesignError(Exception):
    """Base class of every error raised on purpose by smmdesign."""


class ConfigError(SmmDesignError, ValueError):
    """A configuration value is missing, of the wrong type or out of its allowed range."""


class RobotModelError(SmmDesignError):
    """The robot description cannot be loaded or does not fit the model's assumptions."""


class ArtifactError(SmmDesignError):
    """An artifact (task set, SMM cache, design file) is malformed, incomplete or foreign."""
