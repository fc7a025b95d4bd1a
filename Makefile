# The two commands of the README. Both set up everything they need first
# (scripts/setup.sh: Debian packages when root, .venv, the package and its deps).
VENV ?= .venv
STAMP := $(VENV)/.affectlab-installed
DEMO_OUT ?= demo_output

.PHONY: demo test setup clean

$(STAMP): pyproject.toml scripts/setup.sh
	bash scripts/setup.sh $(VENV)

setup: $(STAMP)

demo: $(STAMP)
	$(VENV)/bin/affectlab demo -o $(DEMO_OUT)
	$(VENV)/bin/affectlab reproduce --quick -o $(DEMO_OUT)/reproduce

test: $(STAMP)
	$(VENV)/bin/python -m pytest

clean:
	rm -rf $(DEMO_OUT) .pytest_cache build *.egg-info
