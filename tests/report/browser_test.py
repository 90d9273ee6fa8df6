"""report.html opened in headless Chromium: every picture and video it shows loads.

usage: browser_test.py ADVAT SOURCE_DIR SCREENSHOT_DIR --case experiment|videos|broken

experiment: the short ablation of docs/report.md (`advat experiment configs/ablation_2d.yaml
  --budget 400 validation.every=200 validation.episodes=2`); every trial's resolved.yaml must
  hold those two values, and the experiment's own report.html is checked.
videos: `advat eval --videos 1` plus a GIF, then `advat report` on that directory.
broken: a truncated PNG and MP4 with the right magic bytes: Chromium's check must name both.

Each page is checked twice: on disk (every src and href is a relative path to a file that
exists and has its format's magic bytes; no script, no network address) and in Chromium
(a copy of the page with a small script that records, after load, every <img> that did not
decode and every <video> that reached no metadata). The screenshot of the page is saved in
SCREENSHOT_DIR/<case>.png. Exit 77 (skipped) only when chromium is not installed.
"""

import argparse
import html.parser
import os
import re
import shutil
import subprocess
import sys
import tempfile
import urllib.parse

MAGIC = {".png": [b"\x89PNG\r\n\x1a\n"], ".gif": [b"GIF87a", b"GIF89a"]}

# Marks broken media in the DOM once everything had its chance to load; --dump-dom prints it.
CHECK_SCRIPT = """<script>
function advatCheck(tries) {
  const videos = Array.from(document.querySelectorAll('video'));
  const pending = videos.filter(v => v.readyState < 1 && !v.error);
  if (pending.length > 0 && tries < 100) { setTimeout(() => advatCheck(tries + 1), 100); return; }
  const bad = [];
  for (const img of document.images)
    if (!(img.complete && img.naturalWidth > 0)) bad.push('img ' + img.getAttribute('src'));
  for (const v of videos)
    if (v.readyState < 1 || v.error || v.videoWidth == 0) bad.push('video ' + v.getAttribute('src'));
  const out = document.createElement('pre');
  out.id = 'advat-check';
  out.textContent = 'images=' + document.images.length + ' videos=' + videos.length +
                    ' broken=' + JSON.stringify(bad);
  document.body.appendChild(out);
}
window.addEventListener('load', () => advatCheck(0));
</script>
"""


class Refs(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.src, self.href, self.tags = [], [], []

    def handle_starttag(self, tag, attrs):
        self.tags.append(tag)
        for k, v in attrs:
            if k == "src":
                self.src.append((tag, v))
            if k == "href":
                self.href.append(v)


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def run(cmd, **kw):
    print("+ " + " ".join(cmd), flush=True)
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        fail(f"exit {r.returncode}: {' '.join(cmd)}\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}")
    return r


def check_on_disk(page):
    root = os.path.dirname(page)
    text = open(page, encoding="utf-8").read()
    if "<script" in text.lower():
        fail(f"{page} has a script")
    refs = Refs()
    refs.feed(text)
    for tag, src in refs.src:
        if re.match(r"^[a-z]+:", src) or src.startswith("/"):
            fail(f"{page}: {tag} src {src!r} is not a relative path")
        path = os.path.join(root, urllib.parse.unquote(src))
        if not os.path.isfile(path):
            fail(f"{page}: {tag} src {src!r}: no such file")
        head = open(path, "rb").read(12)
        ext = os.path.splitext(path)[1]
        if ext == ".mp4":
            ok = head[4:8] == b"ftyp"
        else:
            ok = any(head.startswith(m) for m in MAGIC.get(ext, [b"?"]))
        if not ok:
            fail(f"{page}: {src} does not start like a {ext} file")
    csvs = [h for h in refs.href if h.endswith(".csv")]
    for h in refs.href:
        if h.startswith("#"):
            continue
        if re.match(r"^[a-z]+:", h) or h.startswith("/"):
            fail(f"{page}: link {h!r} is not a relative path")
        if not os.path.isfile(os.path.join(root, urllib.parse.unquote(h))):
            fail(f"{page}: link {h!r}: no such file")
    on_disk = []
    for d, _, files in os.walk(root):
        on_disk += [os.path.relpath(os.path.join(d, f), root) for f in files if f.endswith(".csv")]
    missing = sorted(set(on_disk) - {urllib.parse.unquote(h) for h in csvs})
    if missing:
        fail(f"{page}: no link to {missing[:5]}")
    return refs


def check_in_chromium(chromium, page, screenshot):
    root = os.path.dirname(page)
    text = open(page, encoding="utf-8").read()
    # Beside the page, so that its relative paths resolve the same way.
    fd, probe = tempfile.mkstemp(suffix=".html", dir=root)
    with os.fdopen(fd, "w", encoding="utf-8") as f:
        f.write(text.replace("</body>", CHECK_SCRIPT + "</body>"))
    profile = tempfile.mkdtemp(prefix="advat_chromium_")
    flags = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
             "--window-size=1280,2000", "--user-data-dir=" + profile]
    try:
        dom = run(flags + ["--virtual-time-budget=20000", "--dump-dom",
                           "file://" + os.path.abspath(probe)], timeout=300).stdout
        m = re.search(r'<pre id="advat-check">images=(\d+) videos=(\d+) broken=(.*?)</pre>', dom)
        if screenshot:
            run(flags + ["--screenshot=" + screenshot, "file://" + os.path.abspath(page)],
                timeout=300)
    finally:
        os.remove(probe)
        shutil.rmtree(profile, ignore_errors=True)
    if not m:
        fail(f"{page}: the check never ran in Chromium (no #advat-check in the DOM)")
    images, videos, broken = int(m.group(1)), int(m.group(2)), html.unescape(m.group(3))
    print(f"chromium: {page}: {images} images, {videos} videos, broken: {broken}")
    if screenshot:
        if not open(screenshot, "rb").read(8).startswith(MAGIC[".png"][0]):
            fail(f"no screenshot in {screenshot}")
        print(f"screenshot: {screenshot}")
    return images, videos, broken


def broken_case(advat, chromium, work):
    """The check's own power: a PNG and an MP4 that start right but do not decode must be
    reported by Chromium, and a page that shows them must fail."""
    out = os.path.join(work, "broken")
    os.makedirs(os.path.join(out, "videos"))
    with open(os.path.join(out, "cut.png"), "wb") as f:
        f.write(MAGIC[".png"][0] + b"\0\0\0\rIHDR")
    with open(os.path.join(out, "videos", "cut.mp4"), "wb") as f:
        f.write(b"\0\0\0\x18ftypisom" + b"\0" * 64)
    with open(os.path.join(out, "summary.csv"), "w") as f:
        f.write("scenario,ar_mean\n<b>x</b>,1\n")
    run([advat, "report", out])
    page = os.path.join(out, "report.html")
    check_on_disk(page)  # right magic bytes: only the browser can tell
    _, _, broken = check_in_chromium(chromium, page, None)
    for what in ["img cut.png", "video videos/cut.mp4"]:
        if what not in broken:
            fail(f"Chromium's check missed the broken {what}: {broken}")
    if "&lt;b&gt;x&lt;/b&gt;" not in open(page).read():
        fail("a CSV field is not escaped")


def validation_values(resolved):
    """every and episodes of the top-level validation: block of a resolved.yaml."""
    block = re.search(r"^validation:\n((?:  .*\n)+)", open(resolved).read(), re.M)
    if not block:
        fail(f"{resolved}: no validation block")
    top = dict(re.findall(r"^  (\w+): (.*)$", block.group(1), re.M))
    return top.get("every"), top.get("episodes")


def experiment_case(advat, src, work):
    out = os.path.join(work, "ablation")
    run([advat, "experiment", os.path.join(src, "configs/ablation_2d.yaml"), "--budget", "400",
         "validation.every=200", "validation.episodes=2", "--workers", "1", "--out", out],
        timeout=1500)
    resolved = [os.path.join(d, "resolved.yaml") for d, _, f in os.walk(out)
                if "done" in f and "resolved.yaml" in f]
    if len(resolved) != 20:
        fail(f"expected 20 trials (4 arms x 5 seeds), found {len(resolved)}")
    for r in resolved:
        if validation_values(r) != ("200", "2"):
            fail(f"{r}: validation every/episodes are {validation_values(r)}, not 200/2")
    page = os.path.join(out, "report.html")
    if not os.path.isfile(page):
        fail("advat experiment wrote no report.html")
    text = open(page, encoding="utf-8").read()
    for must in ["Table 1", "Paired differences", "learning_curves.png", "evaluation.png",
                 "table.csv", "naive/seed1/resolved.yaml"]:
        if must not in text:
            fail(f"{page} does not show {must!r}")
    return page, 2, 0


def videos_case(advat, src, work):
    out = os.path.join(work, "eval videos")  # a space: links must be encoded
    scenario = os.path.join(src, "scenarios/grid_block_nav.yaml")
    run([advat, "eval", scenario, "--episodes", "3", "--videos", "1", "--out", out,
         "episode.max_steps=60"])
    run([advat, "render", scenario, "--out", os.path.join(out, "map.png"), "--video",
         os.path.join(out, "videos", "episode.gif"), "episode.max_steps=30"])
    run([advat, "report", out])
    return os.path.join(out, "report.html"), 2, 1


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("advat")
    ap.add_argument("source")
    ap.add_argument("screenshots")
    ap.add_argument("--case", choices=["experiment", "videos", "broken"], required=True)
    a = ap.parse_args()
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if not chromium:
        print("SKIP: chromium is not installed (bash .ci/install-deps installs it)")
        return 77
    os.makedirs(a.screenshots, exist_ok=True)
    work = tempfile.mkdtemp(prefix="advat_report_")
    try:
        if a.case == "broken":
            broken_case(os.path.abspath(a.advat), chromium, work)
            print("OK")
            return 0
        case = experiment_case if a.case == "experiment" else videos_case
        page, min_images, min_videos = case(os.path.abspath(a.advat), a.source, work)
        refs = check_on_disk(page)
        images, videos, broken = check_in_chromium(chromium, page,
                                                   os.path.join(a.screenshots, a.case + ".png"))
        if broken != "[]":
            fail(f"{page}: media that did not load in Chromium: {broken}")
        if images < min_images or videos < min_videos:
            fail(f"{page}: {images} images and {videos} videos, expected at least "
                 f"{min_images} and {min_videos}")
        if a.case == "videos" and not any(t == "video" for t, _ in refs.src):
            fail(f"{page}: the MP4 is not a <video>")
    finally:
        shutil.rmtree(work, ignore_errors=True)
    print("OK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
