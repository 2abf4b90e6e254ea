"""The explorer: a local web page that re-solves the gait on every slider move
(``rollerwalk explore``; the page is :mod:`.app`, what it shows :mod:`.view`)."""
