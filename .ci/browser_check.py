"""Open pages of the built documentation in headless Chromium and check them after their scripts ran.

    python .ci/browser_check.py docs/_build/html index.html models/quarter_passive.html validation.html \
        --expect-math models/quarter_passive.html --out docs/_build/screenshots

The site folder is served by ``python -m http.server`` on a free port of 127.0.0.1; Chromium
(``/usr/bin/chromium`` or ``--chromium``) runs headless with a fresh profile and is driven over
the DevTools protocol (``websockets``).  For every page it checks that

* the page answered 200;
* MathJax rendered the math: every Sphinx math element (``.math``) holds MathJax output
  (``mjx-container``), MathJax reported no TeX error (``mjx-merror``), no raw ``\\begin{``,
  ``$$``, ``\\[`` or ``\\(`` is left in the running text (code blocks excepted), and a page
  named by ``--expect-math`` has at least one rendered formula;
* every ``<img>`` loaded (``complete`` and ``naturalWidth > 0``);

and writes a PNG screenshot of the page's top (at most ``--max-height`` pixels) to ``--out``.
Exit status 0 when every page passes, 1 when a check fails, 2 when the browser or the server could
not be run.  The server, the browser and the profile folder are removed at the end.
"""

from __future__ import annotations

import argparse
import base64
import itertools
import json
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--hide-scrollbars", "--mute-audio"]

#: evaluated in the page after its load event; resolves to a JSON-able report
CHECK_JS = r"""
(async () => {
  if (document.readyState !== 'complete') {
    await new Promise(r => window.addEventListener('load', r, {once: true}));
  }
  const mj = window.MathJax;
  let mathjax = 'absent';
  if (mj && mj.startup && mj.startup.promise) {
    await mj.startup.promise;
    mathjax = 'ready ' + (mj.version || '');
  } else if (mj) {
    mathjax = 'configured but not loaded';
  }
  const imgs = Array.from(document.images);
  await Promise.all(imgs.map(img => {
    img.loading = 'eager';
    if (img.complete) return null;
    return new Promise(r => {
      img.addEventListener('load', r, {once: true});
      img.addEventListener('error', r, {once: true});
      setTimeout(r, 20000);
    });
  }));
  const broken = imgs.filter(i => !(i.complete && i.naturalWidth > 0))
                     .map(i => i.getAttribute('src') || i.outerHTML.slice(0, 200));
  const mathEls = Array.from(document.querySelectorAll('.math'));
  const unrendered = mathEls.filter(e => !e.querySelector('mjx-container'))
                            .map(e => e.textContent.trim().slice(0, 120));
  const merrors = Array.from(document.querySelectorAll('mjx-merror'))
                       .map(e => (e.getAttribute('data-mjx-error') || e.textContent).slice(0, 200));
  const skip = 'pre, code, script, style, textarea, mjx-container, .highlight';
  const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT, {
    acceptNode: n => (n.parentElement && n.parentElement.closest(skip)) ? NodeFilter.FILTER_REJECT
                                                                        : NodeFilter.FILTER_ACCEPT});
  const raw = [];
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    if (/\\begin\{|\$\$|\\\[|\\\(/.test(n.nodeValue)) raw.push(n.nodeValue.trim().slice(0, 120));
  }
  const nav = performance.getEntriesByType('navigation')[0];
  return {
    title: document.title, status: nav ? nav.responseStatus : null, mathjax,
    math_elements: mathEls.length, rendered: document.querySelectorAll('mjx-container').length,
    unrendered, tex_errors: merrors, raw_tex: raw,
    images: imgs.length, broken_images: broken,
    height: Math.max(document.documentElement.scrollHeight, document.body.scrollHeight),
  };
})()
"""


class BrowserError(RuntimeError):
    """The browser or the server could not be run (exit status 2)."""


class DevTools:
    """A minimal Chrome DevTools protocol client over one websocket (one page target)."""

    def __init__(self, ws_url: str):
        from websockets.sync.client import connect

        self._connection = connect(ws_url, max_size=None, open_timeout=20)
        self.ws = self._connection.__enter__()  # websockets >= 16 wants the context-manager protocol
        self.ids = itertools.count(1)
        self.events: list[dict] = []

    def call(self, method: str, timeout: float = 60.0, **params):
        msg_id = next(self.ids)
        self.ws.send(json.dumps({"id": msg_id, "method": method, "params": params}))
        deadline = time.monotonic() + timeout
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError(f"{method}: no answer within {timeout:.0f} s")
            msg = json.loads(self.ws.recv(timeout=left))
            if msg.get("id") == msg_id:
                if "error" in msg:
                    raise BrowserError(f"{method}: {msg['error']}")
                return msg.get("result", {})
            if "method" in msg:
                self.events.append(msg)

    def wait_event(self, method: str, timeout: float = 60.0) -> dict:
        for i, ev in enumerate(self.events):
            if ev["method"] == method:
                return self.events.pop(i)
        deadline = time.monotonic() + timeout
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                raise TimeoutError(f"no {method} within {timeout:.0f} s")
            msg = json.loads(self.ws.recv(timeout=left))
            if msg.get("method") == method:
                return msg
            if "method" in msg:
                self.events.append(msg)

    def close(self) -> None:
        self._connection.__exit__(None, None, None)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_http(url: str, timeout: float = 20.0) -> None:
    deadline = time.monotonic() + timeout
    while True:
        try:
            with urllib.request.urlopen(url, timeout=2) as r:
                r.read()
            return
        except Exception as exc:  # not up yet
            if time.monotonic() > deadline:
                raise BrowserError(f"{url} did not answer within {timeout:.0f} s: {exc}") from exc
            time.sleep(0.1)


def start_server(site: Path) -> tuple[subprocess.Popen, str]:
    port = free_port()
    proc = subprocess.Popen([sys.executable, "-m", "http.server", str(port), "--bind", "127.0.0.1",
                             "--directory", str(site)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    base = f"http://127.0.0.1:{port}/"
    try:
        wait_http(base)
    except BrowserError:
        stop(proc)
        raise
    return proc, base


def start_browser(chromium: str, profile: Path, log) -> tuple[subprocess.Popen, int]:
    proc = subprocess.Popen([chromium, *FLAGS, f"--user-data-dir={profile}", "--remote-debugging-port=0",
                             "--window-size=1280,1000", "about:blank"],
                            stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
    port_file = profile / "DevToolsActivePort"
    deadline = time.monotonic() + 60
    while not (port_file.is_file() and port_file.read_text().strip()):
        if proc.poll() is not None:
            raise BrowserError(f"{chromium} exited with status {proc.returncode}")
        if time.monotonic() > deadline:
            stop(proc)
            raise BrowserError(f"{chromium} wrote no DevToolsActivePort within 60 s")
        time.sleep(0.1)
    return proc, int(port_file.read_text().split()[0])


def page_target(port: int) -> str:
    with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=10) as r:
        targets = json.load(r)
    pages = [t for t in targets if t.get("type") == "page"]
    if not pages:
        raise BrowserError("the browser has no page target")
    return pages[0]["webSocketDebuggerUrl"]


def stop(proc: subprocess.Popen | None) -> None:
    if proc is None or proc.poll() is not None:
        return
    proc.terminate()
    try:
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait(timeout=10)


def problems(page: str, report: dict, expect_math: bool) -> list[str]:
    """The failed checks of one page's report (empty when it passes)."""
    out = []
    if report.get("status") not in (200, None):
        out.append(f"HTTP status {report['status']}")
    if report["unrendered"]:
        out.append(f"{len(report['unrendered'])} math element(s) not rendered by MathJax ({report['mathjax']}), "
                   f"first: {report['unrendered'][0]!r}")
    if report["tex_errors"]:
        out.append(f"MathJax TeX errors: {report['tex_errors'][:3]}")
    if report["raw_tex"]:
        out.append(f"raw TeX left in the text: {report['raw_tex'][:3]}")
    if expect_math and report["rendered"] == 0:
        out.append(f"no rendered math on a page that must have some (MathJax: {report['mathjax']})")
    if report["broken_images"]:
        out.append(f"{len(report['broken_images'])} of {report['images']} image(s) not loaded: {report['broken_images'][:5]}")
    return out


def check_pages(site: Path, pages: list[str], out: Path, expect_math: set[str], chromium: str,
                max_height: int, timeout: float) -> int:
    out.mkdir(parents=True, exist_ok=True)
    server = browser = devtools = None
    profile = Path(tempfile.mkdtemp(prefix="lg-chromium-"))
    log_path = profile.parent / (profile.name + ".log")
    failed = 0
    try:
        server, base = start_server(site)
        with open(log_path, "wb") as log:
            browser, port = start_browser(chromium, profile, log)
            devtools = DevTools(page_target(port))
            devtools.call("Page.enable")
            for page in pages:
                t0 = time.monotonic()
                devtools.call("Emulation.setDeviceMetricsOverride", width=1280, height=1000, deviceScaleFactor=1,
                              mobile=False)
                devtools.events.clear()
                nav = devtools.call("Page.navigate", url=base + page)
                if nav.get("errorText"):
                    raise BrowserError(f"{page}: navigation failed: {nav['errorText']}")
                devtools.wait_event("Page.loadEventFired", timeout=timeout)
                res = devtools.call("Runtime.evaluate", timeout=timeout, expression=CHECK_JS, awaitPromise=True,
                                    returnByValue=True)
                if "exceptionDetails" in res:
                    raise BrowserError(f"{page}: check script failed: {res['exceptionDetails']}")
                report = res["result"]["value"]
                height = int(min(max(report["height"], 600), max_height))
                devtools.call("Emulation.setDeviceMetricsOverride", width=1280, height=height, deviceScaleFactor=1,
                              mobile=False)
                time.sleep(0.3)  # let the resized layout paint
                shot = devtools.call("Page.captureScreenshot", format="png")
                png = out / (page.replace("/", "_").removesuffix(".html") + ".png")
                png.write_bytes(base64.b64decode(shot["data"]))
                bad = problems(page, report, page in expect_math)
                failed += bool(bad)
                print(f"{'FAIL' if bad else 'ok  '} {page}: status {report['status']}, MathJax {report['mathjax']}, "
                      f"{report['rendered']} rendered formula(s) of {report['math_elements']} math element(s), "
                      f"{report['images']} image(s) loaded {report['images'] - len(report['broken_images'])}, "
                      f"{time.monotonic() - t0:.1f} s -> {png}")
                for b in bad:
                    print(f"     {b}")
    except (BrowserError, TimeoutError, OSError) as exc:
        print(f"browser check could not run: {exc}", file=sys.stderr)
        if log_path.is_file():
            print(log_path.read_text(errors="replace")[-3000:], file=sys.stderr)
        return 2
    finally:
        if devtools is not None:
            try:
                devtools.call("Browser.close", timeout=5)
            except Exception:
                pass
            devtools.close()
        stop(browser)
        stop(server)
        shutil.rmtree(profile, ignore_errors=True)
        log_path.unlink(missing_ok=True)
    print(f"browser check: {failed} of {len(pages)} page(s) FAILED" if failed
          else f"browser check: all {len(pages)} page(s) pass")
    return 1 if failed else 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("site", type=Path, help="folder of the built HTML site")
    ap.add_argument("pages", nargs="+", help="pages to open, relative to the site folder")
    ap.add_argument("--out", type=Path, default=Path("docs/_build/screenshots"), help="folder for the PNG screenshots")
    ap.add_argument("--expect-math", action="append", default=[], metavar="PAGE",
                    help="a page that must show at least one rendered formula (repeatable)")
    ap.add_argument("--chromium", default="/usr/bin/chromium", help="the browser executable")
    ap.add_argument("--max-height", type=int, default=5000, help="screenshot height limit [px]")
    ap.add_argument("--timeout", type=float, default=120.0, help="per-page load and render limit [s]")
    args = ap.parse_args(argv)
    if not args.site.is_dir():
        ap.error(f"{args.site} is not a folder")
    if shutil.which(args.chromium) is None:
        print(f"browser check could not run: no browser at {args.chromium}", file=sys.stderr)
        return 2
    return check_pages(args.site.resolve(), args.pages, args.out, set(args.expect_math), args.chromium,
                       args.max_height, args.timeout)


if __name__ == "__main__":
    sys.exit(main())
