"""``wheelrail receptance``: (to be written)."""
