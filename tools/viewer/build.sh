#!/usr/bin/env bash
# Builds the viewer's page template: three.js and the viewer's sources (src/)
# bundled by esbuild into one script, inlined into src/template.html. The
# result, OUT.html, opens from disk with no network; `kleg view` fills in the
# plans at @KLEG_PLANS@. Its Content-Security-Policy admits that script and
# the page's style sheet by their hashes, and nothing from anywhere.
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
const crypto = require('crypto');
const fs = require('fs');
const [template, bundle, out] = process.argv.slice(2);
let page = fs.readFileSync(template, 'utf8');
const script = fs.readFileSync(bundle, 'utf8');
// An inline script ends at the first "</script", or a later one after "<!--";
// the markers must stay unique.
if (/<\/script|<!--/i.test(script)) throw new Error('the bundle holds "</script" or "<!--"');
if (script.includes('@KLEG_')) throw new Error('the bundle holds a marker @KLEG_…@');
// The browser hashes the element's text after turning CR LF into LF.
if (script.includes('\r')) throw new Error('the bundle holds a carriage return');
// The Content-Security-Policy lets in only this script and this style sheet, by their SHA-256.
const hash = (text) => `sha256-${crypto.createHash('sha256').update(text, 'utf8').digest('base64')}`;
const style = /<style>([\s\S]*?)<\/style>/.exec(page);
if (!style) throw new Error(`${template} has no <style> element`);
const fill = (marker, text) => {
  const at = page.indexOf(marker);
  if (at < 0 || page.indexOf(marker, at + 1) >= 0) throw new Error(`${template} must hold ${marker} once`);
  page = page.slice(0, at) + text + page.slice(at + marker.length);
};
fill('@KLEG_STYLE_HASH@', hash(style[1]));
fill('@KLEG_SCRIPT_HASH@', hash(script));
fill('@KLEG_VIEWER_SCRIPT@', script);
fs.writeFileSync(out, page);
JS
mv "$out.tmp" "$out"
