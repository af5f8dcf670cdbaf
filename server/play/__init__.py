"""The play protocol's server side (``docs/protocol.md``; the frames are :mod:`demoshape.protocol`'s).

:mod:`.hub`: the games, the one ticker and the sessions; :mod:`.socket`: the ``/api/play`` endpoint and each
socket's reading task; :mod:`.messages`: what each client message does. The names the routes and tests use
are here too.
"""

from demoshape.server.play.hub import Hub, SessionInfo, hash_token
from demoshape.server.play.socket import origin_allowed, router

__all__ = ["Hub", "SessionInfo", "hash_token", "origin_allowed", "router"]
