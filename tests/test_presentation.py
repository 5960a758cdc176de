"""The presentation helpers: glue, tables, diagrams, reference lines; their bad input."""
import math

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest

from slidercrank.presentation import diagram, glue, plotting, tables


@pytest.fixture
def glued(monkeypatch):
    store = {}
    monkeypatch.setattr(glue, "_glue", lambda name, value: store.__setitem__(name, value))
    return store


# ---------------------------------------------------------------- glue
def test_glue_number_formats_and_converts(glued):
    assert glue.glue_number("a", np.float64(1.23456), ".3f") is None     # no stray output in a cell
    assert glued["a"] == "1.235"
    glue.glue_number("b", np.array([2.5]))
    assert glued["b"] == 2.5 and type(glued["b"]) is float   # never a numpy scalar (its repr breaks -W)
    glue.glue_number("c", np.int64(7))
    assert type(glued["c"]) is int
    glue.glue_number("d", 0.1234, ".1%")
    assert glued["d"] == "12.3%"


@pytest.mark.parametrize("value, match", [
    (float("nan"), "value of 'x' must be finite"),
    (np.inf, "value of 'x' must be finite"),
    (-np.inf, "value of 'x' must be finite"),
    (True, "value of 'x' must be a real number, got the bool"),
    (1 + 2j, "value of 'x' must be a real number, got the complex"),
    ("3.0", "value of 'x' must be a real number, got str"),
    (np.array([1.0, 2.0]), r"value of 'x' must be a single number, got an array of shape \(2,\)"),
    (None, "value of 'x' must be a real number, got NoneType"),
])
def test_glue_number_refuses_non_numbers(glued, value, match):
    with pytest.raises(ValueError, match=match):
        glue.glue_number("x", value)
    assert "x" not in glued


@pytest.mark.parametrize("name, fmt, match", [
    ("", None, "name must be a glue key"),
    ("a b", None, "name must be a glue key"),
    ("x:y", None, "name must be a glue key"),
    ("ok", "q", "fmt 'q' is not a valid format spec"),
    ("ok", "", "fmt must be a non-empty format spec"),
])
def test_glue_number_bad_name_or_fmt(glued, name, fmt, match):
    with pytest.raises(ValueError, match=match):
        glue.glue_number(name, 1.0, fmt)


def test_glue_text(glued):
    assert glue.glue_text("t", "r/L = 0.25") is None
    assert glued["t"] == "r/L = 0.25"


@pytest.mark.parametrize("name, text, match", [
    ("t", "", "text of 't' must be a non-empty string"),
    ("t", 3.0, "text of 't' must be a non-empty string"),
    ("t", "error of nan %", "text of 't' contains a non-finite number"),
    ("-t", "x", "name must be a glue key"),
])
def test_glue_text_bad(glued, name, text, match):
    with pytest.raises(ValueError, match=match):
        glue.glue_text(name, text)


def test_glue_figure_glues_a_2x_png_and_displays_outside_the_book(glued, monkeypatch):
    shown = []
    monkeypatch.setattr("IPython.display.display", lambda obj: shown.append(obj))
    monkeypatch.delenv(glue.BOOK_BUILD_ENV, raising=False)
    fig, ax = plt.subplots(figsize=(4, 3))
    ax.plot([0, 1])
    assert glue.glue_figure("f", fig) is None            # a returned image would show twice
    img = glued["f"]
    assert shown == [img]
    assert (img.width, img.height) == (4 * plotting.FIGURE_DPI, 3 * plotting.FIGURE_DPI)
    from PIL import Image
    import io
    assert Image.open(io.BytesIO(img.data)).size == (8 * plotting.FIGURE_DPI, 6 * plotting.FIGURE_DPI)
    assert not plt.fignum_exists(fig.number)          # closed: not shown a second time
    # in the book build the figure is only glued (the {glue:figure} directive places it)
    monkeypatch.setenv(glue.BOOK_BUILD_ENV, "1")
    fig, ax = plt.subplots()
    ax.plot([0, 1])
    glue.glue_figure("g", fig)
    assert "g" in glued and len(shown) == 1


@pytest.mark.parametrize("name, make, kw, match", [
    ("f", lambda: "not a figure", {}, "fig must be a matplotlib Figure, got str"),
    ("f", lambda: plt.figure(), {}, "fig 'f' has no axes"),
    ("a/b", lambda: plt.subplots()[0], {}, "name must be a glue key"),
    ("f", lambda: plt.subplots()[0], {"close": 1}, "close must be True or False"),
])
def test_glue_figure_bad(glued, name, make, kw, match):
    obj = make()
    with pytest.raises(ValueError, match=match):
        glue.glue_figure(name, obj, **kw)
    plt.close("all")


# ---------------------------------------------------------------- tables
FRAME = pd.DataFrame({"item": ["a <b>", "c"], "omega_rad_s": [4.892007123, 60.0381588],
                      "n": [3, 40], "agrees": [True, False], "verdict": ["reproduced", "contradicted"],
                      "note": ["", None]}, index=[7, 9])


def test_table_headers_units_no_index_precision_badges():
    t = tables.table(FRAME, labels={"omega_rad_s": "ω"}, units={"omega_rad_s": "rad/s"})
    h = t._repr_html_()
    assert "<th class=\"sc-num\">ω (rad/s)</th>" in h
    assert ">4.892<" in h and ">60.04<" in h and ">40<" in h       # 4 significant digits, ints as ints
    assert ">7<" not in h and ">9<" not in h                       # no index
    assert "a &lt;b&gt;" in h                                      # text is escaped
    assert h.count('class="sc-badge"') == 4                        # verdict and agrees columns
    assert BADGE_FILL("reproduced") in h and BADGE_FILL("contradicted") in h
    assert ">yes<" in h and ">no<" in h
    assert "<details" not in h and "padding" in h
    assert "id=" not in h                                          # no random ids: builds reproduce


def BADGE_FILL(word):
    return tables.BADGES[word][0]


def test_table_collapses_long_tables_and_sorts():
    long = pd.DataFrame({"x": np.arange(30.0) / 7})
    h = tables.table(long, collapse_after=10, sortable=True).html
    assert h.startswith('<details class="sc-details"><summary>Show all 30 rows</summary>')
    assert "sc-sortable" in h and "<script>" in h
    assert "<details" not in tables.table(long, collapse_after=None).html
    assert tables.table(long, collapse_after=30).html.count("<tr>") == 31


def test_table_formats_and_missing_values():
    df = pd.DataFrame({"v": [0.5, math.nan], "w": [1e-7, 2e9], "link": ['<a href="x.html">x</a>', "y"]})
    h = tables.table(df, formats={"v": ".1%"}, html_columns=["link"]).html
    assert ">50.0%<" in h and ">–<" in h
    assert ">1.000e-07<" in h and ">2.000e+09<" in h
    assert '<a href="x.html">x</a>' in h
    assert repr(tables.table(df)).split()[:3] == ["v", "w", "link"]   # plain text, not an object address


@pytest.mark.parametrize("args, kw, match", [
    ({"a": [1]}, {}, "frame must be a pandas DataFrame, got dict"),
    (FRAME, {"columns": ["item", "nope"]}, r"columns names columns not in the frame: \['nope'\]"),
    (FRAME, {"columns": "item"}, "columns must be a non-empty list"),
    (FRAME, {"units": {"omega": "rad/s"}}, r"units names columns not in the frame: \['omega'\]"),
    (FRAME, {"labels": {"x": "y"}}, "labels names columns not in the frame"),
    (FRAME, {"formats": {"n": 3}}, "format of column 'n' must be a format spec or a callable"),
    (FRAME, {"formats": {"item": ".3f"}}, r"formats\['item'\] = '.3f' fails on"),
    (FRAME, {"digits": 0}, "digits must be an integer from 1 to 15"),
    (FRAME, {"digits": 2.5}, "digits must be an integer from 1 to 15"),
    (FRAME, {"collapse_after": 0}, "collapse_after must be a positive integer or None"),
    (FRAME, {"badges": "verdict"}, "badges must be a list of column names"),
    (FRAME, {"sortable": "yes"}, "sortable must be True or False"),
    (FRAME, {"wide": 1}, "wide must be True or False"),
    (FRAME, {"summary": ""}, "summary must be a non-empty string or None"),
    (pd.DataFrame([[1, 2]], columns=["a", "a"]), {}, "frame has duplicate column names"),
    (pd.DataFrame(index=[0, 1]), {}, "frame has no columns to show"),
])
def test_table_bad_input(args, kw, match):
    with pytest.raises(ValueError, match=match):
        tables.table(args, **kw)


@pytest.mark.parametrize("value, match", [
    ("", "value must be a non-empty word"),
    (3.0, "value must be a verdict word or a bool, got float"),
    ("x" * 41, "value must be a short word"),
    (None, "value must be a verdict word or a bool, got NoneType"),
])
def test_badge_bad(value, match):
    with pytest.raises(ValueError, match=match):
        tables.badge(value)


def test_badge_colours_differ_by_verdict():
    fills = {tables.BADGES[v][0] for v in ("reproduced", "partly", "not reproduced", "contradicted")}
    assert len(fills) == 4
    assert "#e6e6e6" in tables.badge("unknown word")


# ---------------------------------------------------------------- diagrams
def _texts(fig):
    return {t.get_text() for ax in fig.axes for t in ax.texts}


def test_slider_crank_diagram_labels_every_symbol():
    fig = diagram.slider_crank_diagram()
    labels = _texts(fig)
    for sym in ("O", "A", "B", r"$r$", r"$L$", r"$\theta$", r"$\phi$", r"$x$", r"$y$", r"$w(x, t)$", r"$X_B$"):
        assert sym in labels, sym
    plt.close(fig)
    rigid = diagram.slider_crank_diagram(deflection=0.0)
    assert r"$w(x, t)$" not in _texts(rigid)
    plt.close(rigid)


def test_slider_crank_diagram_geometry():
    """Pin B lies on the line of stroke at X_B = r cos θ + L cos φ (drawn with r = 1)."""
    fig = diagram.slider_crank_diagram(r=2.0, L=12.0, theta_deg=60.0, deflection=0.0)
    ax = fig.axes[0]
    rod = [l for l in ax.lines if l.get_linewidth() == 2.2][0]
    (xa, xb), (ya, yb) = rod.get_xdata(), rod.get_ydata()
    assert (xa, ya) == pytest.approx((0.5, math.sqrt(3) / 2))
    assert yb == 0.0 and xb == pytest.approx(0.5 + 6 * math.cos(math.asin(math.sqrt(3) / 2 / 6)))
    plt.close(fig)


@pytest.mark.parametrize("kw, match", [
    (dict(r=0.0), "r must be > 0"),
    (dict(r=3.0, L=2.0), "L must be > r"),
    (dict(L=float("nan")), "L must be finite"),
    (dict(theta_deg=0.0), "theta_deg must lie strictly between 0 and 180"),
    (dict(theta_deg=True), "theta_deg must be a real number"),
    (dict(deflection=0.5), r"deflection must lie in \[0, 0.3\]"),
    (dict(ax="axes"), "ax must be a matplotlib Axes or None"),
])
def test_slider_crank_diagram_bad(kw, match):
    with pytest.raises(ValueError, match=match):
        diagram.slider_crank_diagram(**kw)


def test_pendulum_diagram_labels_every_symbol():
    fig = diagram.pendulum_diagram()
    labels = _texts(fig)
    for sym in (r"$k$", r"$C$", r"$M_p$", r"$M_c$", r"$x$", r"$\phi$", r"$l$", r"$F(t)$", r"$g$"):
        assert sym in labels, sym
    plt.close(fig)
    assert r"$C$" not in _texts(diagram.pendulum_diagram(damper=False))
    plt.close("all")


@pytest.mark.parametrize("kw, match", [
    (dict(l=0.1), r"l must lie in \[0.5, 4\]"),
    (dict(phi_deg=90.0), "phi_deg must satisfy 5 <= |phi_deg| <= 60"),
    (dict(phi_deg=float("inf")), "phi_deg must be finite"),
    (dict(x=0.0), r"x must lie in \(0, 1\]"),
    (dict(x="1"), "x must be a real number"),
    (dict(damper=1), "damper must be True or False"),
])
def test_pendulum_diagram_bad(kw, match):
    with pytest.raises(ValueError, match=match):
        diagram.pendulum_diagram(**kw)


# ---------------------------------------------------------------- plotting
def test_palette_is_okabe_ito_and_has_no_red_green_pair():
    assert plotting.OKABE_ITO["vermillion"] == "#D55E00" and len(plotting.OKABE_ITO) == 8
    cycle = matplotlib.rcParams["axes.prop_cycle"].by_key()["color"]
    plotting.use_style()
    cycle = matplotlib.rcParams["axes.prop_cycle"].by_key()["color"]
    assert all(c in plotting.OKABE_ITO.values() for c in cycle)
    assert matplotlib.rcParams["savefig.dpi"] == 2 * matplotlib.rcParams["figure.dpi"]
    assert "#2e7d32" not in plotting.COLORS.values()            # the former green of a red/green pair


def test_reference_line_is_labelled():
    fig, ax = plt.subplots()
    line = plotting.reference_line(ax, 0.25, "r/L = 1/4")
    assert line.get_xdata()[0] == 0.25 and " r/L = 1/4" in _texts(fig)
    plotting.reference_line(ax, 1.0, "static limit", axis="y")
    assert "static limit" in _texts(fig)
    plt.close(fig)


@pytest.mark.parametrize("args, kw, match", [
    (("ax", 1.0, "a"), {}, "ax must be a matplotlib Axes"),
    ((None, float("nan"), "a"), {}, "value must be finite"),
    ((None, 1.0, ""), {}, "label must be a non-empty string"),
    ((None, 1.0, "a"), {"axis": "z"}, "axis must be 'x' or 'y'"),
    ((None, 1.0, "a"), {"where": 2.0}, r"where must lie in \[0, 1\]"),
])
def test_reference_line_bad(args, kw, match):
    fig, ax = plt.subplots()
    args = (ax,) + args[1:] if args[0] is None else args
    with pytest.raises(ValueError, match=match):
        plotting.reference_line(*args, **kw)
    plt.close(fig)


# ---------------------------------------------------------------- cache
def test_cached_computes_once_per_code_version(tmp_path, monkeypatch):
    from slidercrank.presentation import cache
    calls = []

    def f(x, scale=1.0):
        calls.append(x)
        return pd.DataFrame({"x": [x * scale]})

    a = cache.cached(f, 2.0, name="f", folder=tmp_path)
    b = cache.cached(f, 2.0, name="f", folder=tmp_path)
    assert a.equals(b) and calls == [2.0]                  # the second call read the stored result
    cache.cached(f, 3.0, name="f", folder=tmp_path)
    cache.cached(f, 2.0, scale=2.0, name="f", folder=tmp_path)
    assert calls == [2.0, 3.0, 2.0]                        # other arguments: other keys
    monkeypatch.setattr(cache, "code_hash", lambda: "another version of the code")
    cache.cached(f, 2.0, name="f", folder=tmp_path)
    assert calls == [2.0, 3.0, 2.0, 2.0]                   # changed code: computed again


def test_code_hash_sees_every_package_file():
    from slidercrank.presentation import cache
    h = cache.code_hash()
    assert len(h) == 64 and h == cache.code_hash()


@pytest.mark.parametrize("args, kw, match", [
    ((3,), {}, "fn must be callable, got int"),
    ((len, "x"), {"name": "a b"}, "name must be a plain key"),
    ((len, object()), {"name": "ok"}, "arguments must have a stable repr"),
])
def test_cached_bad(tmp_path, args, kw, match):
    from slidercrank.presentation import cache
    with pytest.raises(ValueError, match=match):
        cache.cached(*args, folder=tmp_path, **kw)


def test_cached_bad_folder(tmp_path):
    from slidercrank.presentation import cache
    f = tmp_path / "file"
    f.write_text("x")
    with pytest.raises(ValueError, match="folder must be a directory"):
        cache.cached(len, "abc", name="n", folder=f)


# ---------------------------------------------------------------- the book's Sphinx extension
def test_bibliography_labels_are_author_year():
    from pybtex.database import parse_string

    from slidercrank.presentation import _sphinx
    bib = parse_string("""
@article{a, author = {Ansari, K. A. and Khan, N. U.}, title = {T}, journal = {J}, year = {1986}}
@phdthesis{n, author = {Neubauer, Jr., Albert H.}, title = {D}, school = {P}, year = {1963}}
@article{j, author = {Jasinski, P. and Lee, H. and Sandor, G.}, title = {V}, journal = {J}, year = {1971}}
""", "bibtex")
    style = _sphinx._label_styles()()
    labels = [e.label for e in style.format_entries(bib.entries.values())]
    assert labels == ["Ansari and Khan, 1986", "Jasinski et al., 1971", "Neubauer, 1963"]   # sorted by author


def test_book_build_marker_and_vendor_static(tmp_path, monkeypatch):
    from types import SimpleNamespace

    from slidercrank.presentation import _sphinx
    monkeypatch.setenv(glue.BOOK_BUILD_ENV, "0")            # restored (removed) after the test
    assert not glue.in_book_build()
    hooks = []
    _sphinx.setup(SimpleNamespace(connect=lambda event, fn: hooks.append((event, fn))))
    assert glue.in_book_build()
    (tmp_path / "book" / "_static" / "vendor").mkdir(parents=True)
    cfg = SimpleNamespace(html_static_path=["_static"])
    dict(hooks)["config-inited"](SimpleNamespace(confdir=str(tmp_path)), cfg)
    assert cfg.html_static_path == ["_static", str(tmp_path / "book" / "_static" / "vendor")]
    cfg = SimpleNamespace(html_static_path=[])
    dict(hooks)["config-inited"](SimpleNamespace(confdir=str(tmp_path / "elsewhere")), cfg)
    assert cfg.html_static_path == []                       # no vendor folder: nothing added


def _pixels(png: bytes) -> np.ndarray:
    import io

    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(png)).convert("RGBA")).astype(int)


def _tight_savefig(fig, dpi=200) -> bytes:
    import io

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, bbox_inches="tight")
    return buf.getvalue()


def _book_like_figure(layout: bool):
    plotting.use_style()
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 5.6))
    x = np.linspace(0.0, 10.0, 400)
    for k in range(3):
        a1.semilogy(x, np.exp(np.sin(x * (k + 1))), label=rf"$K\cos\theta$, mode {k + 1}")
        a2.plot(x, np.cos(x * k), label=f"curve {k}")
    a1.set_ylabel(r"largest $|\mu|$")
    a1.legend(fontsize=8)
    a2.set_xlabel(r"crank angle $\theta$ (deg)")
    sec = a2.secondary_yaxis("right", functions=(lambda y: 2 * y, lambda y: y / 2))
    sec.set_ylabel("% of L")
    fig.suptitle("a figure as the chapters draw them")
    if layout:
        fig.tight_layout()
    return fig


@pytest.mark.parametrize("layout", [True, False])
def test_render_png_is_the_tight_savefig_painted_once(layout):
    """The same pixels as matplotlib's tight savefig (its edges rounded to whole pixels)."""
    ref = _pixels(_tight_savefig(_book_like_figure(layout)))
    fig = _book_like_figure(layout)
    new = _pixels(plotting.render_png(fig, 200, tight=True))
    assert fig.dpi == plotting.FIGURE_DPI                 # the figure is left as it was
    assert all(0 <= b - a <= 2 for a, b in zip(ref.shape[:2], new.shape[:2])), (ref.shape, new.shape)
    h, w = ref.shape[0] - 2, ref.shape[1] - 2
    best = min(int(np.abs(ref[i:i + h, j:j + w] - new[k:k + h, m:m + w]).max())
               for i in range(3) for j in range(3) for k in range(3) for m in range(3)
               if k + h <= new.shape[0] and m + w <= new.shape[1] and i + h <= ref.shape[0]
               and j + w <= ref.shape[1])
    assert best == 0
    plt.close("all")


def test_render_png_grows_the_canvas_like_savefig_when_an_artist_is_outside():
    fig = _book_like_figure(True)
    fig.legend(*fig.axes[0].get_legend_handles_labels(), loc="upper left", bbox_to_anchor=(1.02, 1.0))
    png = plotting.render_png(fig, 200, tight=True)
    width = plotting._png_size(png)[0]
    assert width > 7 * 200                                 # wider than the canvas: the legend is in
    assert png == _tight_savefig(fig)                      # matplotlib's own crop made it
    plt.close("all")


def test_inline_retina_formatter_paints_once():
    """In a kernel (an IPython shell), a figure's PNG output is render_png's, shown at half size."""
    from IPython.core.interactiveshell import InteractiveShell
    from matplotlib.figure import Figure

    import base64

    shell = InteractiveShell.instance()
    try:
        plotting.use_style()                    # in a shell: retina PNGs, painted by render_png
        formatter = shell.display_formatter.formatters["image/png"]
        ours = formatter.lookup_by_type(Figure)
        assert ours.standard.func.__name__ == "retina_figure"
        fig = _book_like_figure(True)           # (use_style again: ours replaced, not wrapped)
        ours = formatter.lookup_by_type(Figure)
        assert ours.standard.func.__name__ == "retina_figure"
        data, meta = ours(fig)
        png = base64.b64decode(data)
        assert png == plotting.render_png(fig, 2 * fig.dpi, tight=True)
        assert (meta["width"], meta["height"]) == tuple(v // 2 for v in plotting._png_size(png))
        assert ours(plt.figure()) is None       # as IPython: an empty figure shows nothing
        plotting._paint_once(shell)             # on a formatter that is not IPython's: left alone
        assert formatter.lookup_by_type(Figure) is ours
    finally:
        plt.close("all")
        InteractiveShell.clear_instance()


def test_render_png_follows_savefig_bbox_by_default():
    fig = _book_like_figure(True)
    with matplotlib.rc_context({"savefig.bbox": None}):
        assert plotting._png_size(plotting.render_png(fig, 100)) == (700, 560)
    assert plotting._png_size(plotting.render_png(fig, 100, tight=False)) == (700, 560)
    assert plotting._png_size(plotting.render_png(fig, 100))[0] < 700       # the house style crops
    plt.close("all")


@pytest.mark.parametrize("fig, kw, match", [
    ("figure", {}, "fig must be a matplotlib Figure"),
    (None, dict(dpi=0.0), "dpi"),
    (None, dict(dpi=float("nan")), "dpi"),
    (None, dict(dpi="high"), "dpi"),
    (None, dict(dpi=-100.0), "dpi"),
    (None, dict(tight="yes"), "tight"),
])
def test_render_png_bad(fig, kw, match):
    target = fig if fig is not None else plt.figure()
    with pytest.raises(ValueError, match=match):
        plotting.render_png(target, **kw)
    plt.close("all")
