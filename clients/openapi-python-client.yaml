# openapi-python-client settings for scripts/generate-client (the generator's version is pinned in pyproject.toml).
project_name_override: demoshape-client
package_name_override: demoshape_client
package_version_override: 0.1.0
post_hooks:
  - "ruff check . --fix-only --quiet --no-cache --isolated --select I,F401,UP"
  - "ruff format . --quiet --no-cache --isolated --line-length 120"
# Downloads and the JSON Lines import are bytes to the client (File / bytes), not types it cannot parse.
content_type_overrides:
  application/zip: application/octet-stream
  application/x-ndjson: application/octet-stream
