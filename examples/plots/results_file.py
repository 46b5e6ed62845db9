"""Opens a kept results file for reading: JSON as written, or gzip-compressed
(`.json.gz`, how the largest campaign files are kept)."""
import gzip


def open_results(path):
    return gzip.open(path, "rt") if path.endswith(".gz") else open(path)
