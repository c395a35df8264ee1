"""The method registry's names, as the tools see them (`ccd-query --list-methods --csv`), for
the runners that take their methods from it. Standard library only."""
import csv
import os
import subprocess
import sys
import tempfile


def registry_methods(bin_dir, methods_csv=None):
    """The registry's method names in registry order; methods.csv (method,label,summary) is
    left at `methods_csv` when given."""
    query = os.path.join(bin_dir, "ccd-query")
    if not os.access(query, os.X_OK):
        sys.exit(f"{os.path.basename(sys.argv[0])}: {query} is missing (make build)")
    with tempfile.TemporaryDirectory() as tmp:
        out = methods_csv or os.path.join(tmp, "methods.csv")
        subprocess.run([query, "--list-methods", "--csv", out], check=True, timeout=60)
        with open(out, newline="") as f:
            return [r["method"] for r in csv.DictReader(f)]
