"""What a person reads: the PDF report (its layout engine, sections and figures), the printed
summary, the compare table and charts. It reads the results, never recomputes them.
"""
