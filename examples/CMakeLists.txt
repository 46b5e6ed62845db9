# Examples, the README's demo and the benchmark harness.
