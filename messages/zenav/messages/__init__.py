"""zenav's wire contract: the typed msgspec messages its services exchange over Zenoh."""
