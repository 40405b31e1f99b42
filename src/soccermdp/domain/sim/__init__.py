"""The 2D simulator: engine, referee, noise, perception (pure, no sockets)."""
