"""A report built from blocks (headings, paragraphs, tables, figures) and rendered twice: Markdown
next to its PNG files, and one self-contained HTML page with the figures embedded."""

from __future__ import annotations

import base64
import html
from dataclasses import dataclass, field
from pathlib import Path
from typing import List, Sequence, Tuple, Union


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


@dataclass
class _Figure:
    path: Path
    caption: str


Block = Union[_Heading, _Paragraph, _Table, _Figure]


def _cell(value: object) -> str:
    if isinstance(value, float):
        return f"{value:.6g}"
    return str(value)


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

    def table(self, headers: Sequence[str], rows: Sequence[Sequence[object]], caption: str = "") -> None:
        self.blocks.append(_Table(list(headers), [list(r) for r in rows], caption))

    def figure(self, path: Path, caption: str) -> None:
        """A PNG already written inside out_dir (see figure_path)."""
        self.blocks.append(_Figure(Path(path), caption))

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
                    lines += [f"*{b.caption}*", ""]
                lines.append("| " + " | ".join(b.headers) + " |")
                lines.append("|" + "---|" * len(b.headers))
                lines += ["| " + " | ".join(_cell(c) for c in row) + " |" for row in b.rows]
                lines.append("")
            elif isinstance(b, _Figure):
                lines += [f"![{b.caption}]({b.path.name})", "", f"*{b.caption}*", ""]
        return "\n".join(lines)

    def html(self) -> str:
        parts = [
            "<!DOCTYPE html><html><head><meta charset='utf-8'>",
            f"<title>{html.escape(self.title)}</title>",
            "<style>body{font-family:sans-serif;max-width:1100px;margin:auto;padding:1em}"
            "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px 8px;"
            "text-align:right}th{background:#eee}img{max-width:100%}figcaption{font-style:italic}</style>",
            "</head><body>",
            f"<h1>{html.escape(self.title)}</h1>",
        ]
        for b in self.blocks:
            if isinstance(b, _Heading):
                parts.append(f"<h{b.level}>{html.escape(b.text)}</h{b.level}>")
            elif isinstance(b, _Paragraph):
                parts.append(f"<p>{html.escape(b.text)}</p>")
            elif isinstance(b, _Table):
                parts.append("<table>")
                if b.caption:
                    parts.append(f"<caption>{html.escape(b.caption)}</caption>")
                parts.append("<tr>" + "".join(f"<th>{html.escape(str(h))}</th>" for h in b.headers) + "</tr>")
                for row in b.rows:
                    parts.append("<tr>" + "".join(f"<td>{html.escape(_cell(c))}</td>" for c in row) + "</tr>")
                parts.append("</table>")
            elif isinstance(b, _Figure):
                data = base64.b64encode(b.path.read_bytes()).decode("ascii")
                parts.append(f"<figure><img src='data:image/png;base64,{data}' alt='{html.escape(b.caption)}'>"
                             f"<figcaption>{html.escape(b.caption)}</figcaption></figure>")
        parts.append("</body></html>")
        return "\n".join(parts)

    def write(self, stem: str = "report") -> Tuple[Path, Path]:
        md, page = self.out_dir / f"{stem}.md", self.out_dir / f"{stem}.html"
        md.write_text(self.markdown())
        page.write_text(self.html())
        return md, page
