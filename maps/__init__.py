"""zenav's shipped maps (map_server YAML + PGM), as the data package ``zenav.maps``."""
