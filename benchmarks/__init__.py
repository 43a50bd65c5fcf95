"""stplc's benchmarks: `python -m benchmarks` runs them all and prints one table of the
ratios measured side by side in that run (see benchmarks/README.md)."""
