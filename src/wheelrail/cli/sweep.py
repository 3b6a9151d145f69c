"""``wheelrail sweep``: (to be written)."""
