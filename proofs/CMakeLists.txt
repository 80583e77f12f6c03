# filled in by the proofs work (issue 10)
