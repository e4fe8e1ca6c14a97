# Solver tests (issue 3) are added here.
