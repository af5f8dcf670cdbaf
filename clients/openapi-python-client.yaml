# openapi-python-client settings for scripts/generate-client (the generator's version is pinned in pyproject.toml).
project_name_override: demoshape-client
package_name_override: demoshape_client
package_version_override: 0.1.0
# No post-hooks (the generator's default runs ruff over its output): the output then depends on the pinned generator
# alone, not on whichever ruff is installed, so tests/api/test_openapi_client.py can compare it byte for byte.
post_hooks: []
# Downloads and the JSON Lines import are bytes to the client (File / bytes), not types it cannot parse.
content_type_overrides:
  application/zip: application/octet-stream
  application/x-ndjson: application/octet-stream
