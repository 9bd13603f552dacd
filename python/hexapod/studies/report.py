"""A report built from blocks (headings, paragraphs, tables, figures) and rendered twice: Markdown
next to its PNG files, and one self-contained HTML page with the figures embedded."""

from __future__ import annotations

import base64
import html
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import List, Sequence, Tuple, Union

import numpy as np

from ..files import write_text


@dataclass
class _Heading:
    text: str
    level: int


@dataclass
class _Paragraph:
    text: str


@dataclass
class _Table:
    headers: Sequence[str]
    rows: Sequence[Sequence[object]]
    caption: str = ""
    source: str = ""  # the code that produced it (small print)
    show: int = 0  # rows shown before the rest is folded (HTML); 0 = all


@dataclass
class _Figure:
    path: Path
    caption: str
    source: str = ""


Block = Union[_Heading, _Paragraph, _Table, _Figure]

_SUPERSCRIPT = str.maketrans("-0123456789", "\u207b\u2070\u00b9\u00b2\u00b3\u2074\u2075\u2076\u2077\u2078\u2079")
_NUMERIC_TEXT = re.compile(r"^\s*[-+\u2212\u00d7]?\d[\d.,]*(\s*(%|ms|s|µs|us|×10.*))?\s*$")


def format_number(value: float) -> str:
    """A float for reading: 4 significant digits in fixed notation from 1e-3 to 1e5 (integers in full
    below 1e7), otherwise 3 as ``1.23×10⁻⁶`` (one token: it cannot break across lines)."""
    if math.isnan(value):
        return "–"
    if math.isinf(value):
        return "∞" if value > 0 else "−∞"
    if value == 0:
        return "0"
    magnitude = abs(value)
    if value == round(value) and magnitude < 1e7:
        return f"{int(value)}"
    if 1e-3 <= magnitude < 1e5:
        digits = max(0, 3 - int(math.floor(math.log10(magnitude))))
        text = f"{value:.{digits}f}"
        return text.rstrip("0").rstrip(".") if "." in text else text
    mantissa, exponent = f"{value:.2e}".split("e")
    mantissa = mantissa.rstrip("0").rstrip(".")
    return f"{mantissa}×10{str(int(exponent)).translate(_SUPERSCRIPT)}"


def _cell(value: object) -> str:
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, (float, np.floating)):
        return format_number(float(value))
    return str(value)


def _md_escape(text: str) -> str:
    """A Markdown table cell: a literal '|' (as in |det J|) would end the cell."""
    return text.replace("|", "\\|")


def _is_numeric(value: object) -> bool:
    if isinstance(value, bool):
        return False
    if isinstance(value, (int, float, np.integer, np.floating)):
        return True
    return isinstance(value, str) and (value in ("–", "-") or bool(_NUMERIC_TEXT.match(value)))


@dataclass
class Report:
    out_dir: Path
    title: str
    blocks: List[Block] = field(default_factory=list)

    def __post_init__(self):
        self.out_dir = Path(self.out_dir)
        self.out_dir.mkdir(parents=True, exist_ok=True)

    def heading(self, text: str, level: int = 2) -> None:
        self.blocks.append(_Heading(text, level))

    def paragraph(self, text: str) -> None:
        self.blocks.append(_Paragraph(text))

    def table(self, headers: Sequence[str], rows: Sequence[Sequence[object]], caption: str = "",
              source: str = "", show: int = 0) -> None:
        """A table; ``caption`` in words, ``source`` the code that made it (small print); with
        ``show`` the HTML page shows that many rows and folds the rest."""
        self.blocks.append(_Table(list(headers), [list(r) for r in rows], caption, source, show))

    def figure(self, path: Path, caption: str, source: str = "") -> None:
        """A PNG already written inside out_dir (see figure_path)."""
        self.blocks.append(_Figure(Path(path), caption, source))

    def figure_path(self, name: str) -> Path:
        return self.out_dir / name

    def markdown(self) -> str:
        lines = [f"# {self.title}", ""]
        for b in self.blocks:
            if isinstance(b, _Heading):
                lines += ["#" * b.level + " " + b.text, ""]
            elif isinstance(b, _Paragraph):
                lines += [b.text, ""]
            elif isinstance(b, _Table):
                if b.caption:
                    lines += [f"*{b.caption}*" + (f" <sub>({b.source})</sub>" if b.source else ""), ""]
                numeric = _numeric_columns(b)
                lines.append("| " + " | ".join(_md_escape(h) for h in b.headers) + " |")
                lines.append("|" + "".join("---:|" if n else ":---|" for n in numeric))
                lines += ["| " + " | ".join(_md_escape(_cell(c)) for c in row) + " |" for row in b.rows]
                lines.append("")
            elif isinstance(b, _Figure):
                lines += [f"![{b.caption}]({b.path.name})", "",
                          f"*{b.caption}*" + (f" <sub>({b.source})</sub>" if b.source else ""), ""]
        return "\n".join(lines)

    def html(self) -> str:
        parts = [
            "<!DOCTYPE html><html><head><meta charset='utf-8'>",
            f"<title>{html.escape(self.title)}</title>",
            "<style>body{font-family:sans-serif;max-width:1100px;margin:auto;padding:1em;line-height:1.4}"
            "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px 8px;"
            "text-align:left;vertical-align:top}th{background:#eee}td.n{text-align:right;"
            "white-space:nowrap;font-variant-numeric:tabular-nums}th.n{text-align:right;max-width:8em}"
            "td:first-child{white-space:nowrap}caption{caption-side:top;text-align:left;"
            "padding:4px 0}img{max-width:100%}figcaption{font-style:italic}.src{display:block;font-size:75%;"
            "color:#666;font-style:normal}.src code{font-size:100%}details summary{cursor:pointer;color:#246}</style>",
            "</head><body>",
            f"<h1>{html.escape(self.title)}</h1>",
        ]
        for b in self.blocks:
            if isinstance(b, _Heading):
                parts.append(f"<h{b.level}>{html.escape(b.text)}</h{b.level}>")
            elif isinstance(b, _Paragraph):
                parts.append(f"<p>{html.escape(b.text)}</p>")
            elif isinstance(b, _Table):
                parts.append(_html_table(b))
            elif isinstance(b, _Figure):
                data = base64.b64encode(b.path.read_bytes()).decode("ascii")
                parts.append(f"<figure><img src='data:image/png;base64,{data}' alt='{html.escape(b.caption)}'>"
                             f"<figcaption>{html.escape(b.caption)}{_source(b.source)}</figcaption></figure>")
        parts.append("</body></html>")
        return "\n".join(parts)

    def write(self, stem: str = "report") -> Tuple[Path, Path]:
        md, page = self.out_dir / f"{stem}.md", self.out_dir / f"{stem}.html"
        write_text(md, self.markdown())
        write_text(page, self.html())
        return md, page


def _numeric_columns(table: _Table) -> List[bool]:
    """A column is right-aligned when every cell is a number (or reads as one)."""
    return [bool(table.rows) and all(_is_numeric(row[k]) for row in table.rows if k < len(row))
            for k in range(len(table.headers))]


def _source(source: str) -> str:
    return f"<span class='src'>source: <code>{html.escape(source)}</code></span>" if source else ""


def _html_rows(table: _Table, rows, numeric: List[bool]) -> str:
    cls = lambda k: " class='n'" if k < len(numeric) and numeric[k] else ""  # noqa: E731
    return "".join("<tr>" + "".join(f"<td{cls(k)}>{html.escape(_cell(c))}</td>" for k, c in enumerate(row))
                   + "</tr>\n" for row in rows)


def _html_table(table: _Table) -> str:
    numeric = _numeric_columns(table)
    head = "<tr>" + "".join(f"<th{' class=n' if n else ''}>{html.escape(str(h))}</th>"
                            for h, n in zip(table.headers, numeric)) + "</tr>\n"
    caption = f"<caption>{html.escape(table.caption)}{_source(table.source)}</caption>" if table.caption else ""
    shown = table.rows if not table.show or len(table.rows) <= table.show else table.rows[:table.show]
    out = f"<table>{caption}\n{head}{_html_rows(table, shown, numeric)}</table>"
    rest = table.rows[len(shown):]
    if rest:
        out += (f"<details><summary>the other {len(rest)} rows</summary><table>\n{head}"
                f"{_html_rows(table, rest, numeric)}</table></details>")
    return out
