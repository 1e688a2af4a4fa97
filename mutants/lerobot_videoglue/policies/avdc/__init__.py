"""AVDC: actions from video dense correspondences."""
