"""One module per `urma` subcommand; each defines ``register(app)``."""
