"""Tables, figures and the paper's numbers from a results folder (see README.md)."""
