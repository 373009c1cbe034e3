"""What the plot tools share (tools/plot_run.py, tools/plot_campaign.py, tools/plot_navigation.py):
imported from the folder of the script that runs, installed beside them."""
import os
import secrets

import matplotlib.pyplot as plt


def save(fig, out):
    """Write the figure under a temporary of a unique name beside OUT, created with O_EXCL and
    O_NOFOLLOW (never an existing file, never through a planted link; mode 0666 less the umask),
    and rename it over OUT: a failed write (a full disk, a file-size limit) leaves no
    half-written picture, and nothing outside the folder is ever written (docs/outputs.md)."""
    flags = os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_NOFOLLOW", 0) | getattr(os, "O_CLOEXEC", 0)
    partial = None
    try:
        for _ in range(100):
            candidate = "%s.%s.partial.png" % (out, secrets.token_hex(3))
            try:
                fd = os.open(candidate, flags, 0o666)
            except FileExistsError:
                continue
            partial = candidate
            break
        if partial is None:
            raise OSError("%s: cannot create a temporary file beside it" % out)
        with os.fdopen(fd, "wb") as f:
            fig.savefig(f, dpi=110, format="png")
        os.replace(partial, out)
    except OSError:
        if partial is not None and os.path.lexists(partial):
            os.remove(partial)
        raise
    finally:
        plt.close(fig)


class BadInput(Exception):
    """An output folder whose files cannot be plotted (exit 2, one line)."""


def read_trajectory(run_dir, min_rows=2):
    """RUN_DIR/trajectory.csv as a numpy record array, checked: at least `min_rows` rows (a run
    stopped at t = 0 has only its header), every row whole (a truncated copy), every number
    finite. BadInput naming the file otherwise."""
    import warnings

    import numpy as np

    path = os.path.join(run_dir, "trajectory.csv")
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # an empty body: a warning, then the row check below
            data = np.atleast_1d(np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding=None,
                                               invalid_raise=True))
    except (OSError, ValueError, TypeError) as ex:
        lines = [l.strip() for l in str(ex).splitlines() if l.strip() and not l.strip().endswith("!")]
        raise BadInput(f"{path}: {lines[0] if lines else type(ex).__name__} (a truncated or damaged file)") from None
    if data.dtype.names is None or data.size < min_rows:
        raise BadInput(f"{path}: {0 if data.dtype.names is None else data.size} rows; a plot needs at least "
                       f"{min_rows} (a run stopped at its start?)")
    for name in data.dtype.names:
        if data.dtype[name].kind in "fi" and not np.all(np.isfinite(data[name])):
            raise BadInput(f"{path}: column {name} holds a cell that is not a finite number")
        if data.dtype[name].kind not in "fiUS":
            raise BadInput(f"{path}: column {name} is not a column of numbers or words")
    return data


def exit_on_bad_input(main):
    """Run main(); a BadInput ends the tool with its one-line message and exit 2."""
    try:
        return main()
    except BadInput as ex:
        import sys

        print(f"{os.path.basename(sys.argv[0])}: {ex}", file=sys.stderr)
        return 2
