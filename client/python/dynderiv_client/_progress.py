"""A progress bar for Client.wait: tqdm's (tqdm.auto: a widget in a
notebook) when tqdm is installed, else a line on stderr redrawn in place."""
import sys


class _TextBar:
    def __init__(self, description):
        self._description = description
        self._shown = -1

    def update(self, percent, postfix):
        whole = int(percent)
        if whole == self._shown:
            return
        self._shown = whole
        filled = whole // 4
        sys.stderr.write(f"\r{self._description} [{'#' * filled:<25}] "
                         f"{percent:5.1f}% {postfix}")
        sys.stderr.flush()

    def close(self):
        if self._shown >= 0:
            sys.stderr.write("\n")


class _TqdmBar:
    def __init__(self, tqdm, description):
        self._bar = tqdm(total=100.0, desc=description, unit="%",
                         bar_format="{l_bar}{bar}| {n:.1f}% [{elapsed}<"
                                    "{remaining}]{postfix}")

    def update(self, percent, postfix):
        self._bar.update(max(0.0, percent - self._bar.n))
        self._bar.set_postfix_str(postfix, refresh=False)

    def close(self):
        self._bar.close()


def progress_bar(description):
    """An object with update(percent, postfix) and close()."""
    try:
        from tqdm.auto import tqdm
    except ImportError:
        return _TextBar(description)
    try:
        return _TqdmBar(tqdm, description)
    except ImportError:
        # tqdm.auto picks the notebook widget, which needs ipywidgets.
        from tqdm.std import tqdm as text_tqdm
        return _TqdmBar(text_tqdm, description)
