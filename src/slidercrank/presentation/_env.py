"""The book build's environment variables, in a module that imports nothing (the build script
reads it before it starts any kernel)."""

#: Environment variable set (to "1") by the book build; its kernels inherit it.
BOOK_BUILD_ENV = "SLIDERCRANK_BOOK_BUILD"

#: Environment variable naming the folder in which ``tools/build_book.py`` records which pages'
#: notebooks have been executed (``awaited.json``: the pages and the build's process id; then
#: ``<page>.done`` or ``<page>.failed`` for each).  Set for the Sphinx phase only, which then
#: starts while the notebooks execute and reads each page once its notebook is in the cache
#: (``presentation._sphinx``).
PAGES_READY_ENV = "SLIDERCRANK_PAGES_READY"
