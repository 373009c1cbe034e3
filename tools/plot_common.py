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
