"""Recording and deterministic replay of zenav's messages in MCAP."""
