"""What the plot tools share (tools/plot_run.py, tools/plot_campaign.py): imported from the
folder of the script that runs, installed beside them."""
import os

import matplotlib.pyplot as plt


def save(fig, out):
    """Write the figure under a temporary name and rename it: a failed write (a full disk, a
    file-size limit) leaves no half-written picture."""
    partial = out + ".partial.png"
    try:
        fig.savefig(partial, dpi=110)
        os.replace(partial, out)
    except OSError:
        if os.path.exists(partial):
            os.remove(partial)
        raise
    finally:
        plt.close(fig)
