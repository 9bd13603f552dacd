"""The report's tables for reading: numbers with 3-4 significant digits, no exponent that can break,
text left and numbers right, long tables folded, captions in words with the code in small print."""
import math

import pytest

from hexapod.studies.report import Report, format_number


@pytest.mark.parametrize("value, text", [
    (16919.0, "16919"), (1.8352, "1.835"), (51.177, "51.18"), (0.8012, "0.8012"), (-0.0312, "-0.0312"),
    (1.4e-14, "1.4×10⁻¹⁴"), (0.000123456, "1.23×10⁻⁴"), (123456.7, "1.23×10⁵"), (0.0, "0"),
    (math.nan, "–"), (math.inf, "∞"),
])
def test_format_number(value, text):
    assert format_number(value) == text


def test_html_table_alignment_folding_and_captions(tmp_path):
    report = Report(tmp_path, "t")
    rows = [[f"variant {k}", 1.5e-13 * (k + 1), k, "yes"] for k in range(12)]
    report.table(["variant", "max error", "cycles", "ok"], rows, "A caption in words.", source="hexapod.x.y", show=5)
    page = report.html()
    assert "<td>variant 0</td><td class='n'>1.5×10⁻¹³</td><td class='n'>0</td><td>yes</td>" in page
    assert "<details><summary>the other 7 rows</summary>" in page
    assert page.index("variant 4") < page.index("<details>") < page.index("variant 5")
    assert "A caption in words.<span class='src'>source: <code>hexapod.x.y</code></span>" in page
    assert "e-13" not in page
    markdown = report.markdown()
    assert "|:---|---:|---:|:---|" in markdown and "variant 11" in markdown  # Markdown keeps every row
