"""The web layer: FastAPI app, play protocol, REST API. Calls into the domain, never the reverse."""
