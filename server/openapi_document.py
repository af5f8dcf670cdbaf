"""The app's OpenAPI schema as committed in ``clients/openapi.json``, built without starting a server.

``scripts/generate-client`` writes it (``python -m demoshape.server.openapi_document``) and generates the Python
client from it; a test compares the committed file with this, so a route changed without regenerating fails.
"""

from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path
from typing import Any

from demoshape.server.app import create_app
from demoshape.server.settings import Settings


def document() -> dict[str, Any]:
    """The schema of an app with default settings (none of which shows in the schema); no lifespan runs."""
    with tempfile.TemporaryDirectory() as tmp:
        return create_app(Settings(data_dir=Path(tmp), researcher_token="unused", embedded_worker=False)).openapi()


def dumps(doc: dict[str, Any]) -> str:
    return json.dumps(doc, indent=2, ensure_ascii=False) + "\n"


if __name__ == "__main__":
    sys.stdout.write(dumps(document()))
