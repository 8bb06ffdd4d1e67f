"""PDF text and page images for the tests, in Python (pypdf, pypdfium2): no system tools."""

from __future__ import annotations

import numpy as np
import pypdfium2 as pdfium
from pypdf import PdfReader


def pdf_text(path) -> str:
    """Text of every page of the PDF, pages separated by a form feed (as poppler's text tool does)."""
    return "\f".join(page.extract_text() for page in PdfReader(path).pages)


def render_pages(path, dpi=50, grey=True) -> list[np.ndarray]:
    """Each page rendered at `dpi`: uint8 arrays, (h, w) greyscale or (h, w, 3) RGB."""
    doc = pdfium.PdfDocument(str(path))
    try:
        images = []
        for i in range(len(doc)):
            page = doc[i]
            bitmap = page.render(scale=dpi / 72, grayscale=grey, rev_byteorder=True)
            images.append(np.array(bitmap.to_numpy()))  # a copy: the view dies with the bitmap
            bitmap.close()
            page.close()
        return images
    finally:
        doc.close()
