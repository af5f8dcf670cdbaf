"""Presentation: Plotly figures built from results documents, and the offline HTML report. No HTTP, no database."""
