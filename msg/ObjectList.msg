Header header
coopdrive/Object[] objects
