"""Runs a Markdown file's Python examples (```pycon blocks) by doctest, as
docs/python.md shows them. `doctest_doc.py DOC` runs every section but the
Dask one ("## Sweeps on a Dask cluster", up to the next "## " heading);
`doctest_doc.py DOC --dask` runs that one only, and exits 77 (CTest's
SKIP_RETURN_CODE) when Dask cannot be imported. Fails when it ran no
example, so that a renamed heading cannot silently skip them."""
import doctest
import re
import sys

DASK_SECTION = "## Sweeps on a Dask cluster"


def split(text):
    """(the text without the Dask section, the Dask section)."""
    start = text.find("\n" + DASK_SECTION + "\n")
    if start < 0:
        return text, ""
    end = re.compile(r"^## ", re.M).search(text, start + len(DASK_SECTION) + 2)
    end = end.start() if end else len(text)
    return text[:start] + text[end:], text[start:end]


def main():
    path, dask = sys.argv[1], "--dask" in sys.argv[2:]
    with open(path, encoding="utf-8") as f:
        rest, section = split(f.read())
    if dask:
        try:
            import distributed  # noqa: F401
        except ImportError as e:
            print(f"skipped: Dask cannot be imported ({e}); install Debian's python3-distributed",
                  file=sys.stderr)
            sys.exit(77)
    text = section if dask else rest
    test = doctest.DocTestParser().get_doctest(text, {}, path, path, 0)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    runner.run(test)
    failed, tried = runner.summarize(verbose=False)
    print(f"{path}{' (Dask section)' if dask else ''}: {tried} examples, {failed} failed")
    sys.exit(1 if failed or not tried else 0)


if __name__ == "__main__":
    main()
