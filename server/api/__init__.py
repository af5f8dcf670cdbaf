"""The REST API under ``/api``: one module per resource in ``routes``, shared dependencies in ``deps``."""
