"""``report.html``: the report as one page that works offline, beside ``report.md``.

The report writer (:mod:`specloco.eval.report`) fills a :class:`Page` from the same data it writes
into report.md — result tables, plots, gait diagrams, robustness plots, videos, spec sets with their
filter reports, run configs — and :meth:`Page.write` writes it atomically. Everything the page needs
is inline (a little CSS and JS) or a relative link into the report folder, so the folder can be
copied or served as it is.

The page's script does two things: sorts a table when a header is clicked (numbers by the value they
stand for, text alphabetically) and, once loaded, checks every image and video, sets
``<html data-media="ok ...">`` (or ``"failed ..."``) and lists failed files at the top of the page.
The browser test reads that attribute back.
"""

from __future__ import annotations

import dataclasses
import html
import math
import os
import re
from collections.abc import Sequence
from pathlib import Path

from specloco._io import atomic_write_text
from specloco.eval.metrics import EvalResult
from specloco.eval.tables import (
    COT_FLAG_NOTE, DASH, any_averaged_cot_flagged, any_cot_flagged, averaged_cot, block_names, fmt_dominant, fmt_pct,
    fmt_speed, speed_cot, horizon_groups,
)

# A cell is its text, or (text, value to sort by) where the text is a formatted number.
Cell = str | tuple[str, float]


@dataclasses.dataclass
class Table:
    """A sortable table.

    Attributes:
      headers: column titles.
      rows: cells per row; a ``(text, value)`` cell sorts by ``value`` (NaN sorts last).
      caption: shown above the table.
      files: (label, relative href) of the same table in other formats.
      footnote: shown below the table (e.g. what a † in it means).
    """

    headers: Sequence[str]
    rows: Sequence[Sequence[Cell]]
    caption: str | None = None
    files: Sequence[tuple[str, str]] = ()
    footnote: str | None = None


def _num(text: str, value: float | None) -> Cell:
    return (text, math.nan if value is None else float(value))


def speed_table(results: Sequence[EvalResult], *, dominant_column: bool = False) -> Table:
    """Tables I/II as one sortable table: a row per method and speed (the Markdown table's blocks
    become the Method column, so sorting by any column keeps each row's method). A CoT that is not
    comparable is marked † and the table's footnote says why."""
    gait = any(r.setting == "mg" for r in results)
    heads = ["Method", "vx (m/s)", "CoT ↓", "Survival ↑", "Success ↑"] + (["Gait match ↑"] if gait else []) \
        + (["Dominant gait"] if dominant_column else [])
    rows = []
    for res, name in zip(results, block_names(results)):
        for s in res.speeds:
            row: list[Cell] = [name, _num(fmt_speed(s.cmd_vx), s.cmd_vx), _num(speed_cot(s), s.cot_mean),
                               _num(fmt_pct(s.survival_rate), s.survival_rate), _num(fmt_pct(s.success_rate), s.success_rate)]
            row += [s.gait_match] if gait else []
            row += [fmt_dominant(s)] if dominant_column else []
            rows.append(row)
    return Table(heads, rows, footnote=COT_FLAG_NOTE if any_cot_flagged(results) else None)


def horizon_table(results: Sequence[EvalResult]) -> Table:
    """Tables III/IV as one sortable table: a row per method and horizon H, metrics averaged over speeds."""
    rows = []
    for m, group in horizon_groups(results):
        for r in group:
            a = r.averaged()
            rows.append([m, DASH if r.horizon is None else _num(str(r.horizon), r.horizon), _num(averaged_cot(a), a["cot"]),
                         _num(fmt_pct(a["survival_rate"]), a["survival_rate"]),
                         _num(fmt_pct(a["success_rate"]), a["success_rate"])])
    return Table(["Method", "H", "CoT ↓", "Survival ↑", "Success ↑"], rows,
                 footnote=COT_FLAG_NOTE if any_averaged_cot_flagged(results) else None)


_INLINE = re.compile(r"`([^`]+)`|\*\*(.+?)\*\*|\[([^\]]+)\]\(([^)\s]+)\)")


def inline(text: str) -> str:
    """HTML of one line of the report's Markdown subset: `code`, **bold**, [text](href); the rest escaped."""
    out, pos = [], 0
    for m in _INLINE.finditer(text):
        out.append(html.escape(text[pos:m.start()]))
        if m.group(1) is not None:
            out.append(f"<code>{html.escape(m.group(1))}</code>")
        elif m.group(2) is not None:
            out.append(f"<strong>{inline(m.group(2))}</strong>")
        else:
            out.append(f'<a href="{html.escape(m.group(4))}">{inline(m.group(3))}</a>')
        pos = m.end()
    out.append(html.escape(text[pos:]))
    return "".join(out)


def _split_row(line: str) -> list[str]:
    return [c.strip() for c in re.split(r"(?<!\\)\|", line.strip().strip("|"))]


def markdown_blocks(text: str) -> str:
    """HTML of a Markdown document in the subset specloco writes (filter reports, notes): headings,
    bullet lists, pipe tables, block quotes and paragraphs. Tables come out sortable."""
    out: list[str] = []
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i].rstrip()
        if not line.strip():
            i += 1
        elif m := re.match(r"(#{1,6})\s+(.*)", line):
            level = min(6, len(m.group(1)) + 2)  # nested inside the page's own sections
            out.append(f"<h{level}>{inline(m.group(2))}</h{level}>")
            i += 1
        elif line.lstrip().startswith("|") and i + 1 < len(lines) and re.match(r"^\s*\|[\s:|-]+\|\s*$", lines[i + 1]):
            heads = _split_row(line)
            i += 2
            body = []
            while i < len(lines) and lines[i].lstrip().startswith("|"):
                body.append(_split_row(lines[i]))
                i += 1
            out.append(_table_html(heads, [[_md_cell(c) for c in r] for r in body], raw=True))
        elif re.match(r"\s*[-*]\s", line):
            items = []
            while i < len(lines) and re.match(r"\s*[-*]\s", lines[i]):
                item = re.sub(r"^\s*[-*]\s+", "", lines[i])
                items.append(f"<li>{inline(item)}</li>")
                i += 1
            out.append("<ul>" + "".join(items) + "</ul>")
        elif line.startswith(">"):
            out.append(f"<blockquote>{inline(line.lstrip('> '))}</blockquote>")
            i += 1
        else:
            para = []
            while i < len(lines) and lines[i].strip() and not re.match(r"\s*([-*]\s|#|\||>)", lines[i]):
                para.append(lines[i].strip())
                i += 1
            out.append(f"<p>{inline(' '.join(para))}</p>")
    return "\n".join(out)


def _md_cell(text: str) -> Cell:
    """A Markdown table cell as (HTML, sort value): numbers like "92.3 %" or "0.049" sort numerically."""
    m = re.fullmatch(r"\s*(-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?)\s*%?\s*", text)
    return (inline(text), float(m.group(1))) if m else inline(text)


def _cell_html(cell: Cell, raw: bool) -> str:
    if isinstance(cell, tuple):
        text, value = cell
        v = "" if not math.isfinite(value) else repr(float(value))
        return f'<td class="n" data-v="{v}">{text if raw else html.escape(text)}</td>'
    return f"<td>{cell if raw else html.escape(cell)}</td>"


def _table_html(headers: Sequence[str], rows: Sequence[Sequence[Cell]], *, raw: bool = False) -> str:
    head = "".join(f'<th tabindex="0">{h if raw else html.escape(h)}</th>' for h in headers)
    body = "\n".join("<tr>" + "".join(_cell_html(c, raw) for c in r) + "</tr>" for r in rows)
    return f'<table class="sortable"><thead><tr>{head}</tr></thead>\n<tbody>\n{body}\n</tbody></table>'


class Page:
    """The HTML report, built in order by the report writer; :meth:`write` renders it."""

    def __init__(self, title: str):
        self.title = title
        self._body: list[str] = []
        self._toc: list[tuple[str, str]] = []

    def heading(self, text: str, level: int = 2) -> None:
        """A section heading (level 2 sections go into the table of contents)."""
        anchor = re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-") or "section"
        if level == 2:
            self._toc.append((anchor, text))
        self._body.append(f'<h{level} id="{anchor}">{inline(text)}</h{level}>')

    def para(self, text: str, cls: str | None = None) -> None:
        """A paragraph in the report's inline Markdown subset."""
        self._body.append(f'<p{f" class={cls!r}" if cls else ""}>{inline(text)}</p>')

    def bullets(self, items: Sequence[str]) -> None:
        """A bullet list; each item in the inline Markdown subset."""
        if items:
            self._body.append("<ul>" + "".join(f"<li>{inline(t)}</li>" for t in items) + "</ul>")

    def table(self, table: Table) -> None:
        """A sortable table with its caption and links to its other formats."""
        if table.caption:
            self._body.append(f'<p class="cap">{inline(table.caption)}</p>')
        self._body.append(_table_html(table.headers, table.rows))
        if table.footnote:
            self._body.append(f'<p class="note">{inline(table.footnote)}</p>')
        if table.files:
            self._body.append('<p class="files">' + " · ".join(
                f'<a href="{html.escape(h)}">{html.escape(label)}</a>' for label, h in table.files) + "</p>")

    def image(self, src: str, caption: str) -> None:
        """A figure (``src`` relative to the report folder); a click opens the full-size file."""
        s = html.escape(src)
        self._body.append(f'<figure><a href="{s}"><img src="{s}" alt="{html.escape(caption)}"></a>'
                          f"<figcaption>{inline(caption)}</figcaption></figure>")

    def gallery(self, rows: Sequence[tuple[Sequence[str], str]], headers: Sequence[str]) -> None:
        """A table whose last column is an image: rows of (text cells, image src)."""
        body = []
        for cells, src in rows:
            s = html.escape(src)
            body.append([html.escape(c) for c in cells] + [f'<a href="{s}"><img class="wide" src="{s}" alt="{s}"></a>'])
        self._body.append(_table_html([html.escape(h) for h in headers], body, raw=True))

    def video(self, src: str, caption: str) -> None:
        """An embedded video (``src`` relative to the report folder)."""
        s = html.escape(src)
        self._body.append(f'<figure><video src="{s}" controls muted loop playsinline preload="metadata"></video>'
                          f'<figcaption>{inline(caption)} (<a href="{s}">file</a>)</figcaption></figure>')

    def details(self, summary: str, *, text: str | None = None, markdown: str | None = None,
                open_: bool = False) -> None:
        """A collapsible block holding preformatted ``text`` or a rendered ``markdown`` document."""
        inner = f"<pre>{html.escape(text)}</pre>" if text is not None else markdown_blocks(markdown or "")
        self._body.append(f"<details{' open' if open_ else ''}><summary>{inline(summary)}</summary>"
                          f'<div class="inner">{inner}</div></details>')

    def render(self) -> str:
        """The whole document."""
        toc = "".join(f'<a href="#{a}">{html.escape(t)}</a>' for a, t in self._toc)
        return (f'<!DOCTYPE html>\n<html lang="en" data-media="pending">\n<head>\n<meta charset="utf-8">\n'
                f'<meta name="viewport" content="width=device-width, initial-scale=1">\n'
                f"<title>{html.escape(self.title)}</title>\n<style>{_CSS}</style>\n</head>\n<body>\n"
                f'<header><h1>{html.escape(self.title)}</h1><nav>{toc}</nav></header>\n'
                f'<p id="media-status" hidden></p>\n<main>\n' + "\n".join(self._body) +
                f"\n</main>\n<script>{_JS}</script>\n</body>\n</html>\n")

    def write(self, path: str | os.PathLike) -> Path:
        """Write the page atomically; returns its path."""
        return atomic_write_text(Path(path), self.render())


_CSS = """
:root{--fg:#1d2125;--mute:#5c6670;--line:#d8dde3;--band:#f3f5f7;--acc:#2257a6}
*{box-sizing:border-box}
body{margin:0;font:15px/1.45 system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;color:var(--fg);background:#fff}
header{position:sticky;top:0;z-index:2;background:#fff;border-bottom:1px solid var(--line);padding:.6rem 1.5rem}
header h1{margin:0;font-size:1.25rem}
nav a{margin-right:1rem;font-size:.85rem}
main{max-width:1180px;padding:0 1.5rem 3rem}
a{color:var(--acc)}
h2{margin-top:2.2rem;border-bottom:2px solid var(--line);padding-bottom:.2rem}
h3{margin-top:1.6rem}
code{background:var(--band);padding:0 .25em;border-radius:3px;font-size:.9em}
blockquote{margin:1rem 0;padding:.4rem .9rem;border-left:4px solid var(--acc);background:var(--band)}
table{border-collapse:collapse;margin:.6rem 0;font-size:.88rem}
th,td{border-bottom:1px solid var(--line);padding:.25rem .6rem;text-align:left;vertical-align:top}
td.n{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}
tbody tr:nth-child(even){background:var(--band)}
th{cursor:pointer;user-select:none;white-space:nowrap;background:#e9edf1}
th[aria-sort=ascending]::after{content:" \\25B2";font-size:.7em}
th[aria-sort=descending]::after{content:" \\25BC";font-size:.7em}
.cap{margin-bottom:0;color:var(--mute)}
.files{margin-top:.2rem;font-size:.85rem}
figure{margin:1rem 0}
figure img,figure video{max-width:100%;border:1px solid var(--line)}
figcaption{color:var(--mute);font-size:.85rem}
img.wide{max-width:560px;width:100%}
details{margin:.5rem 0;border:1px solid var(--line);border-radius:4px}
summary{cursor:pointer;padding:.35rem .7rem;background:var(--band)}
details .inner{padding:.2rem .8rem;overflow-x:auto}
pre{font-size:.8rem;overflow-x:auto}
#media-status{margin:.8rem 1.5rem;padding:.5rem .8rem;background:#fde8e8;border:1px solid #e0a0a0}
"""

_JS = """
(function(){
function key(td){var v=td.getAttribute('data-v');
  if(v!==null)return v===''?[1,0]:[0,parseFloat(v)];return [0,td.textContent.trim().toLowerCase()];}
function cmp(a,b){if(a[0]!==b[0])return a[0]-b[0];return a[1]<b[1]?-1:a[1]>b[1]?1:0;}
document.querySelectorAll('table.sortable').forEach(function(t){
  var ths=t.tHead.rows[0].cells;
  Array.prototype.forEach.call(ths,function(th,i){
    function sort(){var up=th.getAttribute('aria-sort')!=='ascending';
      Array.prototype.forEach.call(ths,function(h){h.removeAttribute('aria-sort');});
      th.setAttribute('aria-sort',up?'ascending':'descending');
      var b=t.tBodies[0],rows=Array.prototype.slice.call(b.rows);
      rows.sort(function(r,s){var x=key(r.cells[i]||r.cells[0]),y=key(s.cells[i]||s.cells[0]);
        if(x[0]!==y[0])return x[0]-y[0];return up?cmp(x,y):cmp(y,x);});
      rows.forEach(function(r){b.appendChild(r);});}
    th.addEventListener('click',sort);
    th.addEventListener('keydown',function(e){if(e.key==='Enter')sort();});});});
function check(tries){
  var bad=[],wait=0,imgs=document.images,vids=document.querySelectorAll('video');
  Array.prototype.forEach.call(imgs,function(im){if(!im.complete)wait++;else if(!im.naturalWidth)bad.push(im.getAttribute('src'));});
  Array.prototype.forEach.call(vids,function(v){
    if(v.error)bad.push(v.getAttribute('src'));else if(v.readyState<1)wait++;});
  if(wait&&tries>0){setTimeout(function(){check(tries-1);},200);return;}
  var n='images='+imgs.length+' videos='+vids.length;
  if(wait)bad.push(wait+' still loading');
  document.documentElement.setAttribute('data-media',bad.length?'failed '+n+': '+bad.join(', '):'ok '+n);
  if(bad.length){var p=document.getElementById('media-status');p.hidden=false;
    p.textContent='Could not load: '+bad.join(', ');}}
window.addEventListener('load',function(){check(100);});
})();
"""
