"""Clients and measurements: the reference bot, load bots, benchmarks, the soak, verify, dev-server helpers.

They drive the app from outside (HTTP, the play socket, the database); the app never imports them.
"""
