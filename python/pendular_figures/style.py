"""Shared matplotlib set-up for every figure (headless backend, sizes, saving)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def new_figure(width=6.0, height=4.0):
    """A figure and axes with the house size."""
    fig, ax = plt.subplots(figsize=(width, height), dpi=100)
    return fig, ax


def save(fig, path):
    """Tight layout, save as PNG, close."""
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def shrink(png):
    """Re-save with a 64-colour palette (a third of the size, no visible change), when
    Pillow is there (it comes with Debian's matplotlib): for the figures kept in docs/."""
    try:
        from PIL import Image
    except ImportError:
        return
    with Image.open(png) as im:
        small = im.convert("RGB").quantize(colors=64, method=Image.Quantize.MEDIANCUT)
    small.save(png, optimize=True)
