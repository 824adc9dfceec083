#!/usr/bin/env bash
# Builds the viewer's page template: three.js and the viewer's sources (src/)
# bundled by esbuild into one script, inlined into src/template.html. The
# result, OUT.html, opens from disk with no network; `kleg view` fills in the
# plans at @KLEG_PLANS@.
#   tools/viewer/build.sh OUT.html [WORK_DIR]
# The npm packages, pinned by package-lock.json, are installed into WORK_DIR
# (default: beside OUT.html), not into the source tree.
set -euo pipefail

source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
out=${1:?usage: build.sh OUT.html [WORK_DIR]}
work=${2:-$(dirname "$out")/viewer-npm}

for tool in node npm; do
  command -v "$tool" >/dev/null || { echo "viewer: $tool not found (tools/install-deps.sh installs it)" >&2; exit 1; }
done
mkdir -p "$work"
# npm ci only when the lock file changed since the last install.
if ! cmp -s "$source_dir/package-lock.json" "$work/package-lock.json" || [ ! -d "$work/node_modules" ]; then
  cp "$source_dir/package.json" "$source_dir/package-lock.json" "$work/"
  (cd "$work" && npm ci --ignore-scripts --no-audit --no-fund --loglevel=error)
fi
rm -rf "$work/src"
cp -r "$source_dir/src" "$work/src"
(cd "$work" && node node_modules/esbuild/bin/esbuild src/main.js --bundle --minify --format=iife \
  --target=es2020 --legal-comments=none --log-level=warning --outfile=bundle.js)

node - "$work/src/template.html" "$work/bundle.js" "$out.tmp" <<'JS'
const fs = require('fs');
const [template, bundle, out] = process.argv.slice(2);
const page = fs.readFileSync(template, 'utf8');
const script = fs.readFileSync(bundle, 'utf8');
// An inline script ends at the first "</script"; the plans' marker must stay unique.
if (/<\/script/i.test(script)) throw new Error('the bundle holds "</script"');
if (script.includes('@KLEG_PLANS@')) throw new Error('the bundle holds the marker @KLEG_PLANS@');
const marker = '@KLEG_VIEWER_SCRIPT@';
const at = page.indexOf(marker);
if (at < 0) throw new Error(`${template} has no ${marker}`);
fs.writeFileSync(out, page.slice(0, at) + script + page.slice(at + marker.length));
JS
mv "$out.tmp" "$out"
