"""``wheelrail reproduce``: (to be written)."""
