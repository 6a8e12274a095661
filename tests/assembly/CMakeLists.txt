vesicle_add_test(assembly_test LABEL quick SOURCES assembly_test.cpp LIBS vesicle_assembly)
