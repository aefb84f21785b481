"""The paper's benchmarks as code: Table I (``table1``) with the paper's rows beside ours."""
