"""The book build's environment variable, in a module that imports nothing (the build script
reads it before it starts any kernel)."""

#: Environment variable set (to "1") by the book build; its kernels inherit it.
BOOK_BUILD_ENV = "SLIDERCRANK_BOOK_BUILD"
