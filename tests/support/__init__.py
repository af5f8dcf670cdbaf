"""Helpers shared by the server and storage tests: a throwaway PostgreSQL cluster and a live server."""
