"""A person in the loop: one session engine, a terminal front end and a browser front end."""
