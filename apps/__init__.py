"""Applications built on the plugin and its dataset tools (run from a checkout; not part of the wheel)."""
