"""Small parsing helpers shared by the stage CLIs."""

from __future__ import annotations

from collections.abc import Callable


def parse_number_list(text: str, flag: str, convert: Callable[[str], float], *, error: type[Exception],
                      kind: str, empty: str) -> tuple:
    """``"0.3,0.5"`` -> (0.3, 0.5) with ``convert`` per item.

    Raises:
      error: "``flag``: ``item`` is not ``kind``" for a bad item; ``empty`` for an empty list.
    """
    out = []
    for t in (t.strip() for t in str(text).split(",")):
        if not t:
            continue
        try:
            out.append(convert(t))
        except ValueError:
            raise error(f"{flag}: {t!r} is not {kind} (in {text!r})") from None
    if not out:
        raise error(empty)
    return tuple(out)
