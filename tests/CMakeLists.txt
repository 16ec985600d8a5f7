# Unit tests (GoogleTest) - filled in below as the suite grows.
