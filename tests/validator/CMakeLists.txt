# filled in by the validator work (issue 3)
