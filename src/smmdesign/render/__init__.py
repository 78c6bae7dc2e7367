"""Headless PyBullet (TinyRenderer) pictures of dual-arm designs."""

from smmdesign.render.picture import Camera, default_camera, render_scene, write_png
from smmdesign.render.scene import RidgeGeometry, Scene, SceneObstacle, build_scene, ridge_mesh

__all__ = ["Camera", "RidgeGeometry", "Scene", "SceneObstacle", "build_scene", "default_camera",
           "render_scene", "ridge_mesh", "write_png"]
