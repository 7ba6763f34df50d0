"""zenav's Zenoh services: thin wrappers that feed decoded messages to the pure modules."""
