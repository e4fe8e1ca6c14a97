# Solvers (issue 3) are added here.
