"""The report as a list of sections (text, tables, figures), rendered to PDF with reportlab and
described in a manifest (JSON: every section and figure with its status and size), so that a
test can check that nothing is missing or empty.

A figure is made in a ``with report.figure(section, name, caption) as fig:`` block: the block
draws on a matplotlib Figure; an exception inside it is caught and recorded (the section then
says the figure failed, with the reason) so that one bad input never stops the report.
"""
import contextlib
import os
import re
import traceback

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from reportlab.lib import colors  # noqa: E402
from reportlab.lib.pagesizes import A4  # noqa: E402
from reportlab.lib.styles import ParagraphStyle, getSampleStyleSheet  # noqa: E402
from reportlab.lib.units import cm  # noqa: E402
from reportlab.pdfbase import pdfmetrics  # noqa: E402
from reportlab.pdfbase.ttfonts import TTFont  # noqa: E402
from reportlab.platypus import (Image, KeepTogether, PageBreak, Paragraph, SimpleDocTemplate,  # noqa: E402
                                Spacer, Table, TableStyle)

from matplotlib.text import Text  # noqa: E402

from .reader import Unreadable  # noqa: E402

# The report's figure style (every module that draws for it imports this one).
FIGURE_STYLE = {"font.size": 8, "axes.titlesize": 8, "legend.fontsize": 7, "figure.dpi": 150}
plt.rcParams.update(FIGURE_STYLE)

# DejaVu (shipped with matplotlib) has the Greek letters the captions use (Δ, ρ, η, φ).
_FONT_DIR = os.path.join(matplotlib.get_data_path(), "fonts", "ttf")
pdfmetrics.registerFont(TTFont("DejaVu", os.path.join(_FONT_DIR, "DejaVuSans.ttf")))
pdfmetrics.registerFont(TTFont("DejaVu-Bold", os.path.join(_FONT_DIR, "DejaVuSans-Bold.ttf")))
pdfmetrics.registerFontFamily("DejaVu", normal="DejaVu", bold="DejaVu-Bold", italic="DejaVu", boldItalic="DejaVu-Bold")

_styles = getSampleStyleSheet()
STYLE = {
    "title": ParagraphStyle("t", parent=_styles["Title"], fontName="DejaVu-Bold", fontSize=20, leading=26),
    "h1": ParagraphStyle("h1", parent=_styles["Heading1"], fontName="DejaVu-Bold", fontSize=14),
    "h2": ParagraphStyle("h2", parent=_styles["Heading2"], fontName="DejaVu-Bold", fontSize=11),
    "body": ParagraphStyle("b", parent=_styles["BodyText"], fontName="DejaVu", fontSize=9, leading=11.5),
    "caption": ParagraphStyle("c", parent=_styles["BodyText"], fontName="DejaVu", fontSize=7.5, leading=9,
                              textColor=colors.HexColor("#333333")),
    "cell": ParagraphStyle("cell", parent=_styles["BodyText"], fontName="DejaVu", fontSize=6.5, leading=7.8),
    "notrun": ParagraphStyle("n", parent=_styles["BodyText"], fontName="DejaVu", fontSize=9,
                             textColor=colors.HexColor("#a04000")),
}


def plain_labels(fig):
    """Every text of the figure with a `$` drawn as it is, not as mathtext: the report writes no
    `$`, so one comes from a run file (a probe's name, a study's label) and an unpaired one would
    stop the figure (issue 28, class 10). The axes' own log-scale labels (\\mathdefault) stay."""
    for t in fig.findobj(Text):
        if "$" in t.get_text() and "\\mathdefault" not in t.get_text():
            t.set_parse_math(False)


def esc(s):
    return str(s).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


# An absolute path of two or more components (not a unit such as m/s: a word character before the
# slash rules it out).
_ABS_PATH = re.compile(r"(?<![\w.)])/(?:[\w.+-]+/)+[\w.+-]*")


def no_machine_paths(text):
    """The text with every absolute path cut to its last two components: the PDF names run and study
    folders, never where they lie on the machine that made it."""
    def cut(m):
        parts = [q for q in m.group(0).split("/") if q]
        return "/".join(parts[-2:])
    return _ABS_PATH.sub(cut, str(text))


class Markup(str):
    """A table cell or text that is reportlab markup already (not escaped)."""


class Section:
    def __init__(self, title, level=1):
        self.title, self.level, self.items = title, level, []
        self.figures = []    # manifest entries

    @property
    def status(self):
        """ok: everything shown; partial: some figures not run, not readable or failed; not run: nothing shown."""
        shown = [f for f in self.figures if f["status"] == "ok"]
        if self.figures and not shown:
            return "not run"
        if len(shown) < len(self.figures):
            return "partial"
        has_content = any(i[0] in ("table", "figure") for i in self.items)
        return "ok" if has_content or not any(i[0] == "notrun" for i in self.items) else "not run"


class Report:
    def __init__(self, figure_dir):
        self.sections = []
        self.figure_dir = figure_dir
        os.makedirs(figure_dir, exist_ok=True)
        self._count = 0

    def section(self, title, level=1):
        s = Section(title, level)
        self.sections.append(s)
        return s

    def text(self, s, text):
        s.items.append(("text", text))

    def not_run(self, s, what, why):
        """Records that `what` could not be shown (inputs missing): said in the PDF and manifest."""
        s.items.append(("notrun", f"{what}: not run ({why})"))
        s.figures.append({"name": what, "status": "not run", "reason": why, "bytes": 0})

    def not_readable(self, s, what, why):
        """Records that `what` could not be shown because a file it reads is unreadable (reader.py)."""
        s.items.append(("notrun", f"{what}: not readable ({why})"))
        s.figures.append({"name": what, "status": "not readable", "reason": why, "bytes": 0})

    def guarded(self, s, what, fn, *args):
        """Runs one part of the report; an unreadable file becomes a 'not readable' entry, any other
        exception a 'failed' one, never a crash."""
        try:
            return fn(*args)
        except Unreadable as e:  # a file this part reads is not what it should be (reader.py)
            self.not_readable(s, what, str(e))
        except Exception as e:  # noqa: BLE001 - the report must always be written
            traceback.print_exc()
            s.figures.append({"name": what, "status": "failed", "reason": f"{type(e).__name__}: {e}", "bytes": 0})
            self.text(s, f"<b>{esc(what)} failed</b>: {esc(type(e).__name__)}: {esc(e)}")

    def table(self, s, rows, widths=None, header=True):
        """rows: list of lists of str (the first row is the header)."""
        s.items.append(("table", rows, widths, header))

    @contextlib.contextmanager
    def figure(self, s, name, caption, size=(6.6, 3.4)):
        self._count += 1
        fig = plt.figure(figsize=size, layout="constrained")
        path = os.path.join(self.figure_dir, f"fig{self._count:03d}_{name}.png")
        entry = {"name": name, "file": path, "caption": caption}
        try:
            yield fig
            plain_labels(fig)
            fig.savefig(path, dpi=150, bbox_inches="tight")
            entry["bytes"] = os.path.getsize(path)
            entry["status"] = "ok"
            s.items.append(("figure", path, caption))
        except NotRun as e:
            entry.update(status="not run", reason=str(e), bytes=0)
            s.items.append(("notrun", f"{caption.split(':')[0]}: not run ({e})"))
        except Unreadable as e:  # a file it reads is not what it should be: named, the rest goes on
            entry.update(status="not readable", reason=str(e), bytes=0)
            s.items.append(("notrun", f"{caption.split(':')[0]}: not readable ({e})"))
        except Exception as e:  # a figure never stops the report
            traceback.print_exc()
            entry.update(status="failed", reason=f"{type(e).__name__}: {e}", bytes=0)
            s.items.append(("notrun", f"figure '{name}' failed: {esc(type(e).__name__)}: {esc(e)}"))
        finally:
            plt.close(fig)
        s.figures.append(entry)

    def image(self, s, name, path, caption):
        """An image another module drew (e.g. fv/compare.py) added as a figure."""
        ok = bool(path) and os.path.exists(path) and os.path.getsize(path) > 0
        entry = {"name": name, "file": path, "caption": caption, "status": "ok" if ok else "failed",
                 "bytes": os.path.getsize(path) if ok else 0}
        if ok:
            s.items.append(("figure", path, caption))
        else:
            entry["reason"] = "image not written"
            s.items.append(("notrun", f"figure '{name}' failed: image not written"))
        s.figures.append(entry)

    # ---- rendering -------------------------------------------------------------------------

    def _flowables(self, width):
        out = []
        for s in self.sections:
            if s.level == 0:
                continue  # the title page is built by render()
            if s.level == 1 and out:
                out.append(PageBreak())
            out.append(Paragraph(esc(s.title), STYLE["h1" if s.level == 1 else "h2"]))
            for item in s.items:
                kind = item[0]
                if kind == "text":
                    out.append(Paragraph(no_machine_paths(item[1]), STYLE["body"]))
                    out.append(Spacer(1, 4))
                elif kind == "notrun":
                    out.append(Paragraph(esc(no_machine_paths(item[1])), STYLE["notrun"]))
                    out.append(Spacer(1, 4))
                elif kind == "figure":
                    _, path, caption = item
                    img = Image(path)
                    scale = min(width / img.imageWidth, 11 * cm / img.imageHeight)
                    img.drawWidth, img.drawHeight = img.imageWidth * scale, img.imageHeight * scale
                    out.append(KeepTogether([img, Paragraph(esc(no_machine_paths(caption)), STYLE["caption"]), Spacer(1, 8)]))
                elif kind == "table":
                    _, rows, widths, header = item
                    cells = [[Paragraph(no_machine_paths(c if isinstance(c, Markup) else esc(c)), STYLE["cell"]) for c in r]
                             for r in rows]
                    t = Table(cells, colWidths=widths, repeatRows=1 if header else 0)
                    style = [("GRID", (0, 0), (-1, -1), 0.25, colors.grey), ("VALIGN", (0, 0), (-1, -1), "TOP"),
                             ("LEFTPADDING", (0, 0), (-1, -1), 2), ("RIGHTPADDING", (0, 0), (-1, -1), 2)]
                    if header:
                        style.append(("BACKGROUND", (0, 0), (-1, 0), colors.HexColor("#dde4ee")))
                    t.setStyle(TableStyle(style))
                    out += [t, Spacer(1, 8)]
        return out

    def render(self, pdf_path, title, title_lines):
        self.pages = 0

        def on_page(canvas, doc):
            self.pages = doc.page
            canvas.setFont("DejaVu", 7)
            canvas.drawRightString(A4[0] - 1.5 * cm, 1 * cm, f"{title} \u2014 page {doc.page}")

        doc = SimpleDocTemplate(pdf_path, pagesize=A4, leftMargin=1.6 * cm, rightMargin=1.6 * cm,
                                topMargin=1.5 * cm, bottomMargin=1.6 * cm, title=title, author="nappe")
        story = [Spacer(1, 4 * cm), Paragraph(esc(title), STYLE["title"]), Spacer(1, 1 * cm)]
        for line in title_lines:
            story.append(Paragraph(no_machine_paths(line), STYLE["body"]))
        story.append(PageBreak())
        story += self._flowables(doc.width)
        doc.build(story, onFirstPage=on_page, onLaterPages=on_page)
        return self.pages

    def manifest(self, pdf_path):
        return {"pdf": os.path.abspath(pdf_path), "bytes": os.path.getsize(pdf_path), "pages": self.pages,
                "sections": [{"title": s.title, "level": s.level, "status": s.status, "figures": s.figures,
                              "tables": sum(1 for i in s.items if i[0] == "table")} for s in self.sections]}


class NotRun(Exception):
    """Raised inside a figure block when its inputs are missing: the figure becomes 'not run'."""
