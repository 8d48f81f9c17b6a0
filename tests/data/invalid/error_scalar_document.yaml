# expect: not-a-mapping 3:1 not a str
# fault: a plain string at the top
just some words
