#!/usr/bin/env bash
# report_browser_test.sh SUPPORTBENCH WORKDIR: report.html as a browser shows it.
#   1. generates a 2-scene set (seed 7, 6 to 8 objects, 3 views) and reports on it (robot
#      tables on, the 2 worst scenes) into WORKDIR/report/report.html;
#   2. headless Chromium at 1280 px loads a copy with a check script appended: every table
#      must fit inside its box (no sideways scroll inside the box), the page must not scroll
#      sideways, every <img> must have loaded, and the worst scene's overlays must be there;
#      the verdict comes back through --dump-dom;
#   3. screenshots the first worst scene (WORKDIR/report/worst.png, the judged edges over the
#      image) and the top of the page (WORKDIR/report/top.png).
# Exit 0 on success, 1 on a failed check, 77 (skipped) without chromium.
set -euo pipefail
bin="$1"
work="$2"
if ! command -v chromium >/dev/null 2>&1; then
  echo "skipped: chromium is not installed (Debian: apt-get install -y chromium; tools/setup.sh" \
    "lists it)"
  exit 77
fi
rm -rf "$work"
mkdir -p "$work/report"

# A small set with views, and its report (robot tables on: the widest table of the page).
"$bin" generate --count 2 --seed 7 --objects 6:8 --out "$work/set" --quiet
"$bin" report "$work/set" --out "$work/report/report.html" --worst 2 --quiet

# Chromium, headless, with a profile of its own; as root it needs --no-sandbox.
browse() {
  chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --no-first-run \
    --user-data-dir="$work/profile" --window-size="$1" --virtual-time-budget=10000 "${@:2}" \
    2>>"$work/chromium.log"
}

# The check: a copy of the page (beside it, so its relative links hold) with a script that
# writes its verdict into the DOM (folded sections opened, so that their tables count; no
# line comments in the script: its lines are joined).
check_script='<script>
window.addEventListener("load", () => {
  const bad = [];
  document.querySelectorAll("details").forEach((d) => { d.open = true; });
  const tables = document.querySelectorAll("table");
  tables.forEach((t, i) => {
    const box = t.closest(".tablebox, .card") || document.body;
    const tr = t.getBoundingClientRect(), br = box.getBoundingClientRect();
    if (tr.right > br.right + 0.5 || box.scrollWidth > box.clientWidth + 0.5) {
      bad.push("table " + i + " (" + (t.className || "plain") + ") is " + Math.round(tr.width) +
               " px in a box of " + Math.round(box.clientWidth) + " px");
    }
  });
  const page = document.documentElement;
  if (page.scrollWidth > window.innerWidth) {
    bad.push("the page is " + page.scrollWidth + " px wide in a " + window.innerWidth + " px window");
  }
  document.querySelectorAll("img").forEach((im) => {
    if (!im.complete || im.naturalWidth === 0) bad.push("image not loaded: " + im.src);
  });
  const overlays = document.querySelectorAll("svg.overlay").length;
  if (overlays === 0) bad.push("no overlay of the graph over the image");
  const verdict = document.createElement("pre");
  verdict.id = "layout-check";
  verdict.textContent = "LAYOUT-CHECK " + (bad.length ? "FAIL: " + bad.join("; ") :
      "OK: " + tables.length + " tables fit at " + window.innerWidth + " px, " + overlays +
      " overlays");
  document.body.appendChild(verdict);
});
</script>'
sed "s#</body>#${check_script//$'\n'/ }</body>#" "$work/report/report.html" >"$work/report/check.html"
dom="$(browse 1280,900 --dump-dom "file://$work/report/check.html")"
verdict="$(grep -oE 'LAYOUT-CHECK (OK|FAIL)[^<]*' <<<"$dom" || true)"
echo "${verdict:-LAYOUT-CHECK missing: the check script did not run}"
[[ "$verdict" == "LAYOUT-CHECK OK"* ]] || exit 1

# Screenshots: the first worst scene (a page of the head and that section alone, beside the
# report: a page scrolled to it screenshots blank in headless mode) and the top of the page.
python3 - "$work/report" <<'PY'
import sys
folder = sys.argv[1]
page = open(folder + "/report.html", encoding="utf-8").read()
start, end = page.index('<h3 id="worst-0"'), page.find('<h3 id="worst-1"')
head = page[: page.index("<body>") + len("<body>")]
with open(folder + "/shot.html", "w", encoding="utf-8") as out:
    out.write(head + page[start : end if end >= 0 else page.index("</body>")] + "</body></html>")
PY
browse 1280,1000 --screenshot="$work/report/worst.png" "file://$work/report/shot.html"
browse 1280,1000 --screenshot="$work/report/top.png" "file://$work/report/report.html"
for png in worst top; do
  size=$(stat -c %s "$work/report/$png.png" 2>/dev/null || echo 0)
  if ((size < 10000)); then
    echo "screenshot $work/report/$png.png missing or blank ($size bytes)"
    exit 1
  fi
  echo "screenshot $work/report/$png.png ($size bytes)"
done
