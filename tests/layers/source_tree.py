"""What the source checks share: the project's C++ files and the report of what they found."""
from pathlib import Path


def source_files(root, folders):
    """(path relative to root, text) of every .h and .cpp file under `folders`, sorted."""
    for folder in folders:
        for path in sorted((Path(root) / folder).rglob("*")):
            if path.suffix in (".h", ".cpp") and path.is_file():
                yield path.relative_to(root).as_posix(), path.read_text(errors="replace")


def report(problems, failure, success):
    """Prints each problem and a closing line; the process exit code."""
    for p in problems:
        print(p)
    print(f"{len(problems)} {failure}" if problems else success)
    return 1 if problems else 0
