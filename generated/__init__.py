# generated, do not edit; regenerate with `landing-gear regenerate` (or `python -m derive`)
"""Generated CasADi model modules; see manifest.json."""
