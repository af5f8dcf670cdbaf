"""The game page and the dashboards: static files served by demoshape itself (package data, no Python here)."""
