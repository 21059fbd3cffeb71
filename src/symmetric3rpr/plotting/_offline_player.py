"""matplotlib's HTML animation player, made to work offline.

:meth:`matplotlib.animation.Animation.to_jshtml` links the font-awesome style
sheet from a CDN for the icons of its buttons; :func:`animation_html` drops
that link and draws each icon as inline SVG.
"""

from __future__ import annotations

import re

from matplotlib import animation

from .style import smallest_text_px


def _svg_icon(body):
    """A 1em inline SVG icon (no font, no namespace URL needed inside HTML)."""
    return (
        f'<svg viewBox="0 0 16 16" width="1em" height="1em" fill="currentColor" '
        f'style="vertical-align:-0.125em">{body}</svg>'
    )


# Inline SVG for the icons of matplotlib's jshtml player (font-awesome class -> icon): they
# draw the same in every browser, with no icon font and no glyph that a system font may lack.
_FA_ICONS = {
    "fa-minus": _svg_icon('<rect x="2" y="7" width="12" height="2"/>'),
    "fa-fast-backward": _svg_icon(
        '<rect x="0.5" y="2" width="1.5" height="12"/>'
        '<polygon points="8.5,2 2,8 8.5,14"/><polygon points="15,2 8.5,8 15,14"/>'
    ),
    "fa-step-backward": _svg_icon(
        '<rect x="2" y="2" width="3" height="12"/><polygon points="14,2 5,8 14,14"/>'
    ),
    "fa-play fa-flip-horizontal": _svg_icon('<polygon points="12,2 2,8 12,14"/>'),
    "fa-pause": _svg_icon(
        '<rect x="3" y="2" width="3.5" height="12"/><rect x="9.5" y="2" width="3.5" height="12"/>'
    ),
    "fa-play": _svg_icon('<polygon points="4,2 14,8 4,14"/>'),
    "fa-step-forward": _svg_icon(
        '<polygon points="2,2 11,8 2,14"/><rect x="11" y="2" width="3" height="12"/>'
    ),
    "fa-fast-forward": _svg_icon(
        '<polygon points="1,2 7.5,8 1,14"/><polygon points="7.5,2 14,8 7.5,14"/>'
        '<rect x="14" y="2" width="1.5" height="12"/>'
    ),
    "fa-plus": _svg_icon(
        '<rect x="2" y="7" width="12" height="2"/><rect x="7" y="2" width="2" height="12"/>'
    ),
}


def _icon(match):
    classes = " ".join(c for c in match.group(1).split() if c != "fa")
    return f'<span aria-hidden="true">{_FA_ICONS.get(classes, "&#8226;")}</span>'


def animation_html(anim):
    r"""The animation as a self-contained HTML player that works with no network.

    :meth:`matplotlib.animation.Animation.to_jshtml` links the font-awesome
    style sheet from a CDN for the icons of its buttons. This removes that
    ``<link>`` and replaces each ``<i class="fa ...">`` icon by an inline SVG
    drawing, so the player scrubs in any browser, offline, whatever its fonts;
    the frames are shown at the full width of the column that holds the player. The frame
    ``<img>`` carries ``data-min-text-px``: the size of the smallest text of the figure in
    pixels of a frame (measured after the last frame is drawn: the texts of a frame keep their
    sizes from frame to frame), for the browser test to scale by the width it is shown at.

    Parameters
    ----------
    anim : matplotlib.animation.Animation

    Returns
    -------
    str
        HTML (frames embedded as base64 images), with no ``http`` URL.
    """
    if not isinstance(anim, animation.Animation):
        raise TypeError(f"anim must be a matplotlib Animation, got {type(anim).__name__}")
    html = anim.to_jshtml()
    html = re.sub(r"<link[^>]*font-awesome[^>]*>", "", html, flags=re.S)
    html = re.sub(r'<i class="fa ([^"]*)"\s*>\s*</i>', _icon, html)
    # The player fills the width of the page's column (its frames are scaled to it).
    html = html.replace('<div class="animation">', '<div class="animation" style="display:block">')
    smallest = smallest_text_px(anim._fig)  # laid out: to_jshtml drew every frame
    html = re.sub(
        r'<img id="(_anim_img\w*)">',
        rf'<img id="\1" style="width:100%;height:auto" data-min-text-px="{smallest:.3f}">',
        html,
    )
    # Any remaining absolute URL would break offline reading: refuse rather than ship it.
    if re.search(r"https?://", html):
        raise RuntimeError("animation HTML still references a network URL")
    return html
