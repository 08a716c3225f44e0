"""PNG figures are saved at a faster zlib level: the same pixels as matplotlib's default encoding."""

import numpy as np
from PIL import Image

from evmdo.plotting import PNG_COMPRESS_LEVEL, RASTER_DPI, pyplot, save_figure


def _figure():
    figure, axis = pyplot().subplots(figsize=(6, 3.5))
    distance = np.linspace(0, 1500, 3000)
    axis.plot(distance, 60 + 50 * np.sin(distance / 30), label="speed")
    axis.fill_between(distance, np.sin(distance / 7), 0, alpha=0.6)
    axis.legend()
    figure.tight_layout()
    return figure


def test_a_saved_png_has_the_pixels_of_the_default_encoding(tmp_path):
    [saved] = save_figure(_figure(), tmp_path, "fast")
    reference = _figure()
    reference.savefig(tmp_path / "default.png", dpi=RASTER_DPI, format="png")
    pyplot().close(reference)
    fast, default = (np.asarray(Image.open(tmp_path / name)) for name in ("fast.png", "default.png"))
    assert saved == tmp_path / "fast.png" and PNG_COMPRESS_LEVEL < 6
    assert fast.shape == default.shape and np.array_equal(fast, default)
