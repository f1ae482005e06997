#!/usr/bin/env bash
# Vendor the book's JavaScript from the npm registry, so the rendered HTML loads nothing from a CDN:
# MathJax 3 (math), RequireJS and @jupyter-widgets/html-manager (widgets in static HTML).
# Pinned versions and sha256 of the registry tarballs; output in book/_vendor/vendor (git-ignored),
# copied by Sphinx into _build/html/_static/vendor.
set -euo pipefail
cd "$(dirname "$0")/.."
out=book/_vendor/vendor
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pkgs=(
  "mathjax@3.2.2 mathjax-3.2.2.tgz 1b9c0a1c44df864e915690558e72adb9cc5203360daefd385084ced3b6c64c09"
  "requirejs@2.3.8 requirejs-2.3.8.tgz 777158e89275e16bd51aec3ef714fbcb5dc45789e7078659933bc814916d7dec"
  "@jupyter-widgets/html-manager@1.0.7 jupyter-widgets-html-manager-1.0.7.tgz b21e796f39be9e9a4c2f9843d362bba0b905bcaa62d4a1c12c52de0f67c244bf"
)
command -v npm >/dev/null || { echo "vendoring the book's JavaScript needs npm (Debian: apt-get install npm)" >&2; exit 1; }
for p in "${pkgs[@]}"; do
  read -r spec file sha <<<"$p"
  (cd "$tmp" && npm pack --silent "$spec" >/dev/null)
  echo "$sha  $tmp/$file" | sha256sum --check --quiet || { echo "checksum mismatch for $spec" >&2; exit 1; }
  mkdir -p "$tmp/${file%.tgz}" && tar -xzf "$tmp/$file" -C "$tmp/${file%.tgz}"
done
rm -rf "$out.new" && mkdir -p "$out.new/html-manager"
cp -r "$tmp/mathjax-3.2.2/package/es5" "$out.new/mathjax"
cp "$tmp/requirejs-2.3.8/package/require.js" "$out.new/require.js"
cp -r "$tmp/jupyter-widgets-html-manager-1.0.7/package/dist/." "$out.new/html-manager/"
rm -f "$out.new"/html-manager/*.map
rm -rf "$out" && mv "$out.new" "$out"
touch book/_vendor/.stamp
echo "vendored MathJax, RequireJS and the widget manager into $out ($(du -sh "$out" | cut -f1))"
