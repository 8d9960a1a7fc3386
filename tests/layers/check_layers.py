#!/usr/bin/env python3
"""The layers of docs/ARCHITECTURE.md, checked: every #include "..." of a product source file must
name a header of its own folder or of a folder its layer may use.  Exit 1 with the offending lines.
usage: check_layers.py SOURCE_DIR"""
import os, re, sys

# folder -> the folders it may include from (its own is always allowed); docs/ARCHITECTURE.md draws it
ALLOWED = {
    'util': [],
    'params': ['util'],
    'controllers': ['params', 'util'],
    'analysis': ['params', 'util'],
    'plugin': ['params', 'util'],
    'render': ['util'],
    'sim': ['plugin', 'controllers', 'render', 'params', 'util'],
    'exp': ['sim', 'plugin', 'controllers', 'analysis', 'params', 'util'],
    'sweep': ['exp', 'sim', 'plugin', 'controllers', 'analysis', 'render', 'params', 'util'],
    'report': ['exp', 'sim', 'plugin', 'controllers', 'analysis', 'render', 'params', 'util'],
    'view': ['exp', 'sim', 'plugin', 'controllers', 'analysis', 'render', 'params', 'util'],
    'lib': ['exp', 'sim', 'plugin', 'controllers', 'analysis', 'render', 'params', 'util'],
    'cli': ['lib', 'report', 'sweep', 'view', 'exp', 'sim', 'plugin', 'controllers', 'analysis', 'render', 'params', 'util'],
}

root = sys.argv[1] if len(sys.argv) > 1 else '.'
owner = {}  # header file name -> folder
for d in ALLOWED:
    for f in os.listdir(os.path.join(root, d)):
        if f.endswith('.h'):
            if f in owner:
                print(f'{d}/{f}: a header of the same name is in {owner[f]}/ too')
            owner[f] = d
# the public headers: the API is lib/'s, the controller ABI controllers/' (ctl_plugin.c implements it)
PUBLIC = {'mmcsim.h': 'lib', 'controller.h': 'controllers'}
for f in os.listdir(os.path.join(root, 'include', 'mmcsim')):
    if f not in PUBLIC:
        bad_public = f'include/mmcsim/{f}: a public header no layer owns (PUBLIC in {sys.argv[0]})'
        print(bad_public)
        sys.exit(1)
    owner[f] = PUBLIC[f]
bad = []
checked = 0
for d, ok in ALLOWED.items():
    for f in sorted(os.listdir(os.path.join(root, d))):
        if not f.endswith(('.c', '.h')):
            continue
        for n, line in enumerate(open(os.path.join(root, d, f)), 1):
            m = re.match(r'\s*#\s*include\s+"([^"]+)"', line)
            if not m:
                continue
            checked += 1
            h = os.path.basename(m.group(1))
            if h.endswith('_list.h') and h not in owner:  # X-macro lists live beside their headers
                continue
            o = owner.get(h)
            if o is None:
                bad.append(f'{d}/{f}:{n}: includes "{m.group(1)}", which no layer has')
            elif o != d and o not in ok:
                bad.append(f'{d}/{f}:{n}: {d}/ may not use {o}/ ("{h}"); allowed: {" ".join(ok) or "nothing"}')
for b in bad:
    print(b)
print(f'layers: {checked} includes checked in {len(ALLOWED)} folders, {len(bad)} outside the allowed layers')
sys.exit(1 if bad or checked == 0 else 0)
