"""The Meta-World evaluation suite: blind baselines on all 50 tasks, the suite chosen from them by a stated rule,
the policies' runs on it (one JSON per policy and training seed), and `benchmarks/RESULTS.md` generated from those
JSONs. The protocol's constants are in `benchmarks.suite.protocol`."""
