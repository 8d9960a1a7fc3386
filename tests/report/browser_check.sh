#!/usr/bin/env bash
# The report's page in a real browser (Debian's chromium, headless): usage browser_check.sh DIR SHOT.png
#  - loads DIR/index.html inside a page of ours that counts, once everything has loaded, the images
#    that did not load (complete with no pixels) and prints the count into its own DOM (--dump-dom);
#  - fails on any console message of level error or warning the page logs (chromium's log on stderr);
#  - keeps a screenshot of the page's top (SHOT.png).
# Exit 0 when all images loaded and the console is clean; 1 otherwise (what was wrong on stderr).
set -euo pipefail
dir=$(cd "$1" && pwd)
shot=$2
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then echo "browser_check: chromium is not installed (Debian: chromium; scripts/test.sh installs it)" >&2; exit 1; fi
tmp=$(mktemp -d /tmp/mmc_browser_XXXXXX)
trap 'rm -rf "$tmp"' EXIT
cat > "$dir/.browser_check.html" <<HTML
<!DOCTYPE html><html><head><meta charset=utf-8><title>check</title></head><body>
<iframe id=r src="index.html" style="width:1200px;height:800px"></iframe>
<pre id=out>not loaded</pre>
<script>
window.addEventListener('load', function () {
  var d = document.getElementById('r').contentDocument;
  if (!d) { document.getElementById('out').textContent = 'RESULT no-access'; return; }
  var imgs = d.images, bad = [];
  for (var i = 0; i < imgs.length; i++)
    if (!imgs[i].complete || imgs[i].naturalWidth === 0) bad.push(imgs[i].getAttribute('src'));
  document.getElementById('out').textContent = 'RESULT images ' + imgs.length + ' missing ' + bad.length + ' ' + bad.join(' ');
});
</script></body></html>
HTML
flags=(--headless --no-sandbox --disable-gpu --no-first-run --user-data-dir="$tmp/profile" --allow-file-access-from-files)
timeout 120 "$browser" "${flags[@]}" --enable-logging=stderr --log-level=0 --virtual-time-budget=10000 \
  --dump-dom "file://$dir/.browser_check.html" > "$tmp/dom.html" 2> "$tmp/log.txt" || true
rm -f "$dir/.browser_check.html"
result=$(grep -o '<pre id="out">[^<]*' "$tmp/dom.html" | sed 's/<pre id="out">//' || true)
echo "browser_check: $result"
rc=0
case "$result" in
  "RESULT images "*" missing 0 ") ;;
  *) echo "browser_check: images did not load: $result" >&2; rc=1 ;;
esac
n_img=$(echo "$result" | awk '{print $3}')
if [ "${n_img:-0}" -lt 1 ]; then echo "browser_check: no image on the page" >&2; rc=1; fi
# console messages the pages logged (chromium: "INFO:CONSOLE(...)] "text", source: URL (line)"), ours
# excluded; any from the report is an error: it has no script
if grep 'CONSOLE' "$tmp/log.txt" | grep -v '\.browser_check\.html' > "$tmp/console.txt"; then
  echo "browser_check: console messages from the report:" >&2; cat "$tmp/console.txt" >&2; rc=1
fi
timeout 120 "$browser" "${flags[@]}" --window-size=1280,2400 --hide-scrollbars --virtual-time-budget=10000 \
  --screenshot="$tmp/shot.png" "file://$dir/index.html" > /dev/null 2>&1 || true
if [ -s "$tmp/shot.png" ]; then cp "$tmp/shot.png" "$shot"; else echo "browser_check: no screenshot" >&2; rc=1; fi
exit $rc
