"""VideoGlue (GHIL-Glue): filtered subgoals for a goal-conditioned low-level policy."""
