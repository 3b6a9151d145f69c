"""``wheelrail simulate``: (to be written)."""
