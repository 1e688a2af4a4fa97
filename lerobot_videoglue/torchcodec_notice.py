"""One line instead of LeRobot's ~100-line torchcodec traceback on machines without FFmpeg's shared libraries.

LeRobot chooses its video decoder with `get_safe_default_video_backend()` every time a dataset config is built (even
with `--dataset.video_backend=pyav`), and where torchcodec is installed but FFmpeg 4-8's shared libraries are not, it
logs torchcodec's whole loading traceback before falling back to PyAV. `shorten_torchcodec_fallback_warning()`
(called when the plugin is imported, which LeRobot's commands do before parsing) replaces that record's text by one
line; the fallback itself is LeRobot's and unchanged. Installing FFmpeg's libraries (Debian: `apt-get install
ffmpeg`) makes torchcodec load instead.
"""

import logging

LEROBOT_IMPORT_UTILS_LOGGER = "lerobot.utils.import_utils"
SHORT_NOTICE = ("torchcodec cannot load FFmpeg's shared libraries (FFmpeg 4-8 not installed), so LeRobot decodes "
                "videos with pyav; install FFmpeg (e.g. apt-get install ffmpeg) to use torchcodec")


class ShortTorchcodecFallback(logging.Filter):
    """Rewrites LeRobot's torchcodec fallback warning to `SHORT_NOTICE`; lets every other record through as it is."""

    def filter(self, record: logging.LogRecord) -> bool:
        message = record.getMessage()
        if "libtorchcodec" in message and "Falling back to 'pyav'" in message:
            record.msg, record.args = SHORT_NOTICE, ()
        return True


def shorten_torchcodec_fallback_warning() -> None:
    """Install `ShortTorchcodecFallback` on LeRobot's import-utils logger (once)."""
    logger = logging.getLogger(LEROBOT_IMPORT_UTILS_LOGGER)
    if not any(isinstance(f, ShortTorchcodecFallback) for f in logger.filters):
        logger.addFilter(ShortTorchcodecFallback())
