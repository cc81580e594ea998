# Reading numbers out of text the user typed (header only).
ildvs_library(ildvs_text)
