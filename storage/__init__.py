"""Storage: SQLAlchemy models, Alembic migrations and data functions (which take a session, never commit)."""
