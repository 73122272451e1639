#!/usr/bin/env bash
# Build the docs site into site/ (or the folder given) with `mkdocs build --strict`, offline.
# A broken link, a page missing from the nav or a page that references a remote script or
# stylesheet fails the build. Needs: .venv/bin/pip install -r requirements-docs.txt
set -euo pipefail
export NO_MKDOCS_2_WARNING=1
SITE=$(realpath -m "${1:-$(dirname "$0")/../site}")
cd "$(dirname "$0")/.."
MKDOCS=.venv/bin/mkdocs
if [[ ! -x $MKDOCS ]]; then
  echo "build_docs: $MKDOCS not found; install the docs tools: .venv/bin/pip install -r requirements-docs.txt" >&2
  exit 2
fi
# nothing in the build may fetch from the network
export NO_PROXY='*' no_proxy='*' HTTP_PROXY=http://127.0.0.1:9 HTTPS_PROXY=http://127.0.0.1:9
"$MKDOCS" build --strict --clean --site-dir "$SITE"
# the built pages may load scripts, stylesheets, fonts and images from site/ only
remote=$(grep -rhoE '<(script|link|img|iframe)[^>]+(src|href)="(https?:)?//[^"]+"' "$SITE" --include='*.html' \
  | grep -vE '<link[^>]+rel="(canonical|alternate)"' || true)
if [[ -n $remote ]]; then
  echo "build_docs: the site references remote resources:" >&2
  echo "$remote" | sort -u >&2
  exit 1
fi
echo "build_docs: $SITE built ($(find "$SITE" -name '*.html' | wc -l) pages), every script and stylesheet local"
