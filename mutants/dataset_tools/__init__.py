"""Console tools that write LeRobotDataset v3: Meta-World demos, actionless videos, language-labelled episodes."""
