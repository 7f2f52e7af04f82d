#!/usr/bin/env python3
"""Makes the deployable site (dist/) from a release build of the web app (www/), for
scripts/build_site.sh.

- Every file but index.html and sw.js gets its content hash in its name (rotorlab_web_bg.wasm
  becomes rotorlab_web_bg.3f9c0a1b2c4d.wasm), and the references to it are rewritten: a host may
  let browsers cache these files for ever, and a new build is never mixed with an old one.
- Every reference is relative, so the site works from any sub-path (a GitHub project page).
- sw.js, a service worker, keeps the files of this build in a cache named after the build: after
  the first visit the page opens offline; a new build replaces the old cache. index.html carries
  data-offline="yes", which tells main.js to register it (www/, the development build, has none).
- The wasm and the JavaScript get brotli (.br, when the brotli tool is there) and gzip (.gz)
  copies beside them, for hosts that serve precompressed files (scripts/serve.py does).
"""

import argparse
import gzip
import hashlib
import json
import os
import shutil
import subprocess
import sys

HASH_CHARS = 12
# Files of www/ the site needs, in the order their references must be rewritten: a file's hash
# is taken after the names it refers to have been replaced by their hashed ones.
WASM = "pkg/rotorlab_web_bg.wasm"
GLUE = "pkg/rotorlab_web.js"
MAIN = "main.js"
WORKER = "sim_worker.js"
STYLE = "style.css"
INDEX = "index.html"
COMPRESSED_SUFFIXES = (".wasm", ".js")


def hashed_name(name, data):
    stem, ext = os.path.splitext(name)
    return f"{stem}.{hashlib.sha256(data).hexdigest()[:HASH_CHARS]}{ext}"


def replace_once(text, old, new, where):
    """`text` with `old` replaced by `new`; `old` must occur exactly once (else the build of the
    web app changed shape and the site would be broken: stop)."""
    count = text.count(old)
    if count != 1:
        sys.exit(f"make_dist: expected one {old!r} in {where}, found {count}")
    return text.replace(old, new)


def read(src, name):
    with open(os.path.join(src, name), "rb") as f:
        return f.read()


def write(dst, name, data):
    path = os.path.join(dst, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data)
    return path


def compress(path, source=None):
    """Writes PATH.gz and (with the brotli tool) PATH.br. `source`: a file of www/ with the same
    bytes, whose copies scripts/build_web.sh wrote already: they are reused where they are up to
    date (brotli at quality 11 takes most of a minute on the 9 MB wasm)."""
    for suffix in (".gz", ".br"):
        packed = source + suffix if source else None
        # Whole seconds: the compressors copy the file's time at that resolution.
        if packed and os.path.isfile(packed) and int(os.path.getmtime(packed)) >= int(os.path.getmtime(source)):
            shutil.copyfile(packed, path + suffix)
        elif suffix == ".gz":
            with open(path, "rb") as f:
                data = f.read()
            with open(path + ".gz", "wb") as f:
                f.write(gzip.compress(data, compresslevel=9, mtime=0))
        elif shutil.which("brotli"):
            subprocess.run(["brotli", "-q", "11", "-k", "-f", path], check=True)


SERVICE_WORKER = """// RotorLab's service worker (written by scripts/make_dist.py): keeps this build's files in
// the cache CACHE so that the page opens offline after the first visit. The page itself
// (index.html) is fetched from the network first, so a new build is seen when online, and from
// this build's copy offline; the content-hashed files never change, so they come from the cache
// first. A new build has a new sw.js (its cache name hashes every file, index.html too), which
// the browser installs, and whose activation drops the old cache.
const CACHE = %(cache)s;
const FILES = %(files)s;

self.addEventListener("install", (event) => {
  // Past the HTTP cache: a host may let browsers keep index.html for minutes, and the copy kept
  // here must be this build's.
  const fresh = FILES.map((u) => new Request(u, { cache: "reload" }));
  event.waitUntil(caches.open(CACHE).then((c) => c.addAll(fresh)).then(() => self.skipWaiting()));
});

self.addEventListener("activate", (event) => {
  event.waitUntil(
    caches.keys()
      .then((keys) => Promise.all(keys.filter((k) => k.startsWith("rotorlab-") && k !== CACHE).map((k) => caches.delete(k))))
      .then(() => self.clients.claim()));
});

self.addEventListener("fetch", (event) => {
  const request = event.request;
  if (request.method !== "GET") return;
  if (request.mode === "navigate") {
    // The page: the network's newest, else this build's copy (offline).
    event.respondWith(fetch(request).catch(() => caches.match("./", { cacheName: CACHE })));
    return;
  }
  event.respondWith(caches.match(request, { cacheName: CACHE }).then((hit) => hit || fetch(request)));
});
"""


def service_worker(cache, files):
    return SERVICE_WORKER % {"cache": json.dumps(cache), "files": json.dumps(files, indent=2)}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--from", dest="src", default="www")
    parser.add_argument("--to", dest="dst", default="dist")
    args = parser.parse_args()
    src, dst = args.src, args.dst
    for name in (WASM, GLUE, WORKER, MAIN, STYLE, INDEX):
        if not os.path.isfile(os.path.join(src, name)):
            sys.exit(f"make_dist: {os.path.join(src, name)} is missing: run scripts/build_web.sh release first")
    if os.path.isdir(dst):
        shutil.rmtree(dst)
    os.makedirs(dst)

    names = {}
    wasm = read(src, WASM)
    names[WASM] = hashed_name(WASM, wasm)
    glue = read(src, GLUE).decode()
    glue = replace_once(glue, "'rotorlab_web_bg.wasm'", repr(os.path.basename(names[WASM])), GLUE).encode()
    names[GLUE] = hashed_name(GLUE, glue)
    worker = read(src, WORKER).decode()
    worker = replace_once(worker, '"./pkg/rotorlab_web.js"', json.dumps("./" + names[GLUE]), WORKER).encode()
    names[WORKER] = hashed_name(WORKER, worker)
    main_js = read(src, MAIN).decode()
    main_js = replace_once(main_js, '"./pkg/rotorlab_web.js"', json.dumps("./" + names[GLUE]), MAIN)
    main_js = replace_once(main_js, '"./sim_worker.js"', json.dumps("./" + names[WORKER]), MAIN).encode()
    names[MAIN] = hashed_name(MAIN, main_js)
    style = read(src, STYLE)
    names[STYLE] = hashed_name(STYLE, style)
    index = read(src, INDEX).decode()
    index = replace_once(index, 'href="style.css"', f'href="{names[STYLE]}"', INDEX)
    index = replace_once(index, 'src="main.js"', f'src="{names[MAIN]}"', INDEX)
    index = replace_once(index, '<html lang="en">', '<html lang="en" data-offline="yes">', INDEX)

    for name, data in ((WASM, wasm), (GLUE, glue), (WORKER, worker), (MAIN, main_js), (STYLE, style)):
        path = write(dst, names[name], data)
        if path.endswith(COMPRESSED_SUFFIXES):
            # The wasm is copied unchanged: its compressed copies are www/'s.
            compress(path, os.path.join(src, name) if data is wasm else None)
    write(dst, INDEX, index.encode())
    # GitHub Pages: serve the files as they are (no Jekyll processing).
    write(dst, ".nojekyll", b"")

    files = ["./"] + [names[n] for n in (STYLE, MAIN, WORKER, GLUE, WASM)]
    # The build's name: its file names (which hash their contents), its index.html and the
    # worker's own text, so that any change gives a new worker and a new cache.
    digest = hashlib.sha256("\n".join(files).encode())
    digest.update(index.encode())
    digest.update(SERVICE_WORKER.encode())
    build = digest.hexdigest()[:HASH_CHARS]
    write(dst, "sw.js", service_worker(f"rotorlab-{build}", files).encode())
    total = sum(os.path.getsize(os.path.join(d, f)) for d, _, fs in os.walk(dst) for f in fs)
    print(f"make_dist: {dst}/ written (build {build}, {total} bytes with the compressed copies)")
    for name in (INDEX, "sw.js", *[names[n] for n in (STYLE, MAIN, WORKER, GLUE, WASM)]):
        print(f"  {name}")


if __name__ == "__main__":
    main()
