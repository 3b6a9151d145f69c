"""``wheelrail geometry``: (to be written)."""
