"""zenav's shipped scenarios (the paper's and the generated set), as the data package
``zenav.scenarios``."""
