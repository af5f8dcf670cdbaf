"""Background work: analyses and learning runs as persistent jobs, and the executors that compute them."""
