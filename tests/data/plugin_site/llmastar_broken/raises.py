raise RuntimeError("this plugin's import fails on purpose")
