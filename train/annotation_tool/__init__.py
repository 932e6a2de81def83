"""The annotation tool: a local web page to annotate real photos the paper's way (docs/annotate.md).

edits.py   the page's edit log (polygon / brush regions, E_R scribbles, erasers) replayed onto an
           annotation with the metric's own rasterisers, and the masks the metric derives from it
store.py   the photo folder, annotation files (atomic save, every previous version kept), status, export
drafts.py  the page's autosaved drafts (one per photo, owned by the page that wrote it)
security.py  ASGI guards: Host / Origin checks (DNS rebinding, CSRF), request size limit, headers
server.py  the Starlette app (JSON API + the page in static/)
The CLI is train/annotate.py.
"""
